#!/usr/bin/python3
"""Draw the paper's figures (Fig. 5, 6, 7 and a place field) from one SIL run's data file, or Fig. 5 and 6 from
a telemetry recording of a simulated run (host/plots/recording.py says how it is read).

    /usr/bin/python3 host/plots/leash_plot.py RUN_DATA.json --out DIR
    /usr/bin/python3 host/plots/leash_plot.py --recording REC.jsonl --world WORLD.yaml --scenario S \
        [--reproduction-after-s T] --out DIR

The input format is documented field by field in docs/figures.md. The tool checks the whole file before it
draws anything, so a simulator bug shows up as one message naming the offending key (exit code 2) and no
figure, never as a traceback. Exit codes: 0 written, 1 a figure could not be written, 2 bad input or usage.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import matplotlib
import numpy as np
from matplotlib import colormaps
from matplotlib.axes import Axes
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon, Rectangle
from matplotlib.ticker import MaxNLocator

from recording import RecordingError, run_data_from_recording

# Headless: CI and the simulator's host have no display. Figures are built without pyplot, so nothing above has
# picked a backend yet.
matplotlib.use("Agg")

SCENARIOS = ("circuit", "pick-and-place")
BASIN_PANELS = (("open", "(a) no object"), ("small", "(b) small object"), ("big", "(c) big object"))

ARROW_LENGTH_M = 0.25
CONTEXT_RING_RADIUS_M = 0.15
ROOM_MARGIN_M = 0.15
DPI = 150

LEARNING_GRAY = "0.78"
CORRECTION_COLOUR = "crimson"
REPRODUCTION_GRAY = "0.35"
BASIN_GRAY = "0.45"
BASIN_REACHED_COLOUR = "tab:green"
BASIN_MISSED_COLOUR = "tab:red"
PLACE_CELL_COLORMAP = "turbo"


# ----------------------------------------------------------------------------------------------------------------
# Reading and checking the run data
# ----------------------------------------------------------------------------------------------------------------


class RunDataError(Exception):
    """Bad input: the message names the file or the key, and is all the user sees."""


class _Node:
    """A JSON value with the key path that reached it, so that every error can say where it is."""

    def __init__(self, value: object, path: str) -> None:
        self.value = value
        self.path = path

    def fail(self, problem: str) -> RunDataError:
        where = f"key '{self.path}'" if self.path else "the top level"
        return RunDataError(f"{where}: {problem}")

    def _child_path(self, name: str) -> str:
        return f"{self.path}.{name}" if self.path else name

    def _mapping(self) -> dict:
        if not isinstance(self.value, dict):
            raise self.fail("expected an object")
        return self.value

    def key(self, name: str) -> _Node:
        mapping = self._mapping()
        if name not in mapping:
            raise RunDataError(f"missing key '{self._child_path(name)}'")
        return _Node(mapping[name], self._child_path(name))

    def optional_key(self, name: str) -> _Node | None:
        mapping = self._mapping()
        return _Node(mapping[name], self._child_path(name)) if name in mapping else None

    def items(self) -> list[_Node]:
        if not isinstance(self.value, list):
            raise self.fail("expected an array")
        return [_Node(item, f"{self.path}[{i}]") for i, item in enumerate(self.value)]

    def number(self) -> float:
        # bool is an int in Python; a JSON true is not a coordinate.
        if isinstance(self.value, bool) or not isinstance(self.value, (int, float)):
            raise self.fail("expected a number")
        if not math.isfinite(self.value):
            raise self.fail("expected a finite number")
        return float(self.value)

    def integer(self) -> int:
        if isinstance(self.value, bool) or not isinstance(self.value, int):
            raise self.fail("expected an integer")
        return self.value

    def count(self) -> int:
        value = self.integer()
        if value < 0:
            raise self.fail("expected a count (>= 0)")
        return value

    def boolean(self) -> bool:
        if not isinstance(self.value, bool):
            raise self.fail("expected true or false")
        return self.value

    def string(self) -> str:
        if not isinstance(self.value, str):
            raise self.fail("expected a string")
        return self.value

    def points_m(self) -> np.ndarray:
        """An array of [x, y] pairs as an (n, 2) array; empty is allowed (nothing to draw)."""
        points = [[coordinate.number() for coordinate in point.items_exactly(2)] for point in self.items()]
        return np.array(points, dtype=float).reshape(-1, 2)

    def items_exactly(self, size: int) -> list[_Node]:
        items = self.items()
        if len(items) != size:
            raise self.fail(f"expected {size} values, found {len(items)}")
        return items


@dataclass(frozen=True)
class Block:
    name: str
    x_m: float
    y_m: float
    size_x_m: float
    size_y_m: float
    yaw_rad: float
    colour_rgb: tuple[float, float, float]  # 0..1, as matplotlib wants it


@dataclass(frozen=True)
class World:
    room_width_m: float
    room_depth_m: float
    blocks: list[Block]


@dataclass(frozen=True)
class PlaceCell:
    index: int
    x_m: float
    y_m: float
    orientation_rad: float


@dataclass(frozen=True)
class Context:
    index: int
    x_m: float
    y_m: float
    place_cell: int  # negative: recruited in no place cell, drawn at its own position
    inhibits: int
    changed_winner_steps: int
    obstacle_ahead: bool = False  # it encodes the obstacle neuron on; run-data files before 2026-12-23 lack it


@dataclass(frozen=True)
class Correction:
    round: int
    x_m: float
    y_m: float


@dataclass(frozen=True)
class PlaceField:
    cell: int
    distance_m: np.ndarray
    activity: np.ndarray
    half_max_radius_m: float


@dataclass(frozen=True)
class BasinTrajectory:
    points_m: np.ndarray       # (n, 2), the first point is the start
    first_block: str           # the first block it arrived at, "" for none
    reached_target: bool


@dataclass(frozen=True)
class BasinMap:
    target_block: str          # "" when the scenario has no goal block
    coverage: float | None     # share of the starts that reached the target first
    trajectories: list[BasinTrajectory]


@dataclass(frozen=True)
class RunData:
    scenario: str
    seed: int
    world: World
    place_cells: list[PlaceCell]
    contexts: list[Context]
    learning_xy_m: np.ndarray
    reproduction_xy_m: np.ndarray
    basins: dict[str, BasinMap] | None  # keyed by gripper state: open, small, big
    place_field: PlaceField | None
    corrections: list[Correction] | None


def _positive_length_m(node: _Node) -> float:
    value = node.number()
    if value <= 0.0:
        raise node.fail("expected a length > 0")
    return value


def _colour_rgb(node: _Node) -> tuple[float, float, float]:
    channels = []
    for channel in node.items_exactly(3):
        value = channel.integer()
        if not 0 <= value <= 255:
            raise channel.fail("expected a colour channel in 0..255")
        channels.append(value / 255.0)
    return (channels[0], channels[1], channels[2])


def _block(node: _Node) -> Block:
    return Block(
        name=node.key("name").string(),
        x_m=node.key("x_m").number(),
        y_m=node.key("y_m").number(),
        size_x_m=_positive_length_m(node.key("size_x_m")),
        size_y_m=_positive_length_m(node.key("size_y_m")),
        yaw_rad=node.key("yaw_rad").number(),
        colour_rgb=_colour_rgb(node.key("colour")),
    )


def _world(node: _Node) -> World:
    return World(
        room_width_m=_positive_length_m(node.key("room_width_m")),
        room_depth_m=_positive_length_m(node.key("room_depth_m")),
        blocks=[_block(item) for item in node.key("blocks").items()],
    )


def _place_cell(node: _Node) -> PlaceCell:
    return PlaceCell(
        index=node.key("index").count(),
        x_m=node.key("x_m").number(),
        y_m=node.key("y_m").number(),
        orientation_rad=node.key("orientation_rad").number(),
    )


def _context(node: _Node, place_cell_indices: set[int]) -> Context:
    place_cell_node = node.key("place_cell")
    place_cell = place_cell_node.integer()
    if place_cell >= 0 and place_cell not in place_cell_indices:
        raise place_cell_node.fail(f"no place cell has index {place_cell}")
    return Context(
        index=node.key("index").count(),
        x_m=node.key("x_m").number(),
        y_m=node.key("y_m").number(),
        place_cell=place_cell,
        inhibits=node.key("inhibits").count(),
        changed_winner_steps=node.key("changed_winner_steps").count(),
        obstacle_ahead=obstacle.boolean() if (obstacle := node.optional_key("obstacle_ahead")) is not None else False,
    )


def _basin_trajectory(node: _Node) -> BasinTrajectory:
    points_node = node.key("points")
    points = points_node.points_m()
    if len(points) == 0:
        raise points_node.fail("expected at least one point (the start)")
    return BasinTrajectory(points_m=points, first_block=node.key("first_block").string(),
                           reached_target=node.key("reached_target").boolean())


def _basins(node: _Node) -> dict[str, BasinMap]:
    basins = {}
    for state, _ in BASIN_PANELS:
        map_node = node.key(state)
        coverage_node = map_node.key("coverage")
        coverage = None if coverage_node.value is None else coverage_node.number()
        if coverage is not None and not 0.0 <= coverage <= 1.0:
            raise coverage_node.fail("expected a share in [0, 1] or null")
        basins[state] = BasinMap(target_block=map_node.key("target_block").string(), coverage=coverage,
                                 trajectories=[_basin_trajectory(item) for item in map_node.key("trajectories").items()])
    return basins


def _place_field(node: _Node) -> PlaceField:
    cell = node.key("cell").count()
    distance_node = node.key("distance_m")
    activity_node = node.key("activity")
    distance_m = np.array([item.number() for item in distance_node.items()])
    activity = np.array([item.number() for item in activity_node.items()])
    if len(distance_m) != len(activity):
        raise activity_node.fail(f"has {len(activity)} values but '{distance_node.path}' has {len(distance_m)}")
    if len(distance_m) == 0:
        raise distance_node.fail("expected at least one measurement")
    return PlaceField(
        cell=cell,
        distance_m=distance_m,
        activity=activity,
        half_max_radius_m=node.key("half_max_radius_m").number(),
    )


def _unique_indices(kind: str, nodes: list[_Node], indices: list[int]) -> None:
    """Indices must be unique: contexts refer to place cells by index, and a duplicate would make that ambiguous."""
    seen: set[int] = set()
    for node, index in zip(nodes, indices):
        if index in seen:
            raise node.key("index").fail(f"{kind} index {index} appears twice")
        seen.add(index)


def _scenario(node: _Node) -> str:
    scenario = node.string()
    if scenario not in SCENARIOS:
        raise node.fail(f"expected one of {', '.join(SCENARIOS)}, found '{scenario}'")
    return scenario


def _place_cells(node: _Node) -> list[PlaceCell]:
    nodes = node.items()
    place_cells = [_place_cell(item) for item in nodes]
    _unique_indices("place cell", nodes, [cell.index for cell in place_cells])
    return place_cells


def _corrections(node: _Node) -> list[Correction]:
    return [Correction(round=item.key("round").count(), x_m=item.key("x_m").number(), y_m=item.key("y_m").number())
            for item in node.items()]


def _contexts(node: _Node, place_cells: list[PlaceCell]) -> list[Context]:
    place_cell_indices = {cell.index for cell in place_cells}
    nodes = node.items()
    contexts = [_context(item, place_cell_indices) for item in nodes]
    _unique_indices("context", nodes, [context.index for context in contexts])
    return contexts


def parse_run_data(document: object) -> RunData:
    """Check a decoded JSON document against the format of docs/figures.md and return it typed. Keys are checked
    in the order the format lists them, so the first error reported is the first one in the file."""
    root = _Node(document, "")
    scenario = _scenario(root.key("scenario"))
    seed = root.key("seed").integer()
    world = _world(root.key("world"))
    place_cells = _place_cells(root.key("place_cells"))
    contexts = _contexts(root.key("contexts"), place_cells)
    trajectories = root.key("trajectories")
    learning_xy_m = trajectories.key("learning").points_m()
    reproduction_xy_m = trajectories.key("reproduction").points_m()
    basins = root.optional_key("basins")
    place_field = root.optional_key("place_field")
    corrections = root.optional_key("corrections")
    return RunData(
        scenario=scenario,
        seed=seed,
        world=world,
        place_cells=place_cells,
        contexts=contexts,
        learning_xy_m=learning_xy_m,
        reproduction_xy_m=reproduction_xy_m,
        basins=_basins(basins) if basins is not None else None,
        place_field=_place_field(place_field) if place_field is not None else None,
        corrections=_corrections(corrections) if corrections is not None else None,
    )


def load_run_data(path: Path) -> RunData:
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise RunDataError(f"cannot read '{path}': {error}") from None
    try:
        document = json.loads(text)
    except json.JSONDecodeError as error:
        where = f"line {error.lineno} column {error.colno}"
        raise RunDataError(f"'{path}' is not valid JSON: {error.msg} at {where}") from None
    return parse_run_data(document)


# ----------------------------------------------------------------------------------------------------------------
# Drawing
# ----------------------------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ContextRole:
    """How Fig. 5 draws a context: the paper's circle / square / star code."""

    marker: str
    size_pt: float
    face_colour: str  # white for the inert ones, so that a circle is not taken for a place cell's dot
    label: str


CONTEXT_IDLE = ContextRole("o", 5.0, "white", "context, inhibits nothing")
CONTEXT_INHIBITS = ContextRole("s", 5.0, "white", "context, inhibits PCs that do not win")
CONTEXT_USED = ContextRole("*", 12.0, "gold", "context, changes the winner")
CONTEXT_USED_ON_OBSTACLE = ContextRole("*", 12.0, "red", "context with an obstacle ahead, changes the winner")
CONTEXT_ROLES = (CONTEXT_IDLE, CONTEXT_INHIBITS, CONTEXT_USED, CONTEXT_USED_ON_OBSTACLE)


def context_role(context: Context) -> ContextRole:
    """Star wins over square: a context that changed the winner is 'used' whatever it inhibits at the end."""
    if context.changed_winner_steps > 0:
        return CONTEXT_USED_ON_OBSTACLE if context.obstacle_ahead else CONTEXT_USED
    if context.inhibits > 0:
        return CONTEXT_INHIBITS
    return CONTEXT_IDLE


def block_corners_m(block: Block) -> np.ndarray:
    """The four corners of a block's footprint, yawed about its centre (counter-clockwise from +x)."""
    half_x, half_y = block.size_x_m / 2.0, block.size_y_m / 2.0
    local = np.array([[-half_x, -half_y], [half_x, -half_y], [half_x, half_y], [-half_x, half_y]])
    cos_yaw, sin_yaw = math.cos(block.yaw_rad), math.sin(block.yaw_rad)
    rotation = np.array([[cos_yaw, -sin_yaw], [sin_yaw, cos_yaw]])
    return local @ rotation.T + np.array([block.x_m, block.y_m])


def _label_colour(colour_rgb: tuple[float, float, float]) -> str:
    """Black on light blocks, white on dark ones, so that the name stays readable on any colour."""
    luminance = 0.2126 * colour_rgb[0] + 0.7152 * colour_rgb[1] + 0.0722 * colour_rgb[2]
    return "black" if luminance > 0.5 else "white"


def draw_world(ax: Axes, world: World) -> None:
    """Room outline and blocks; also fixes the view to the room so every figure of a run has the same frame."""
    ax.add_patch(Rectangle((0.0, 0.0), world.room_width_m, world.room_depth_m, fill=False, edgecolor="black",
                           linewidth=1.5))
    for block in world.blocks:
        ax.add_patch(Polygon(block_corners_m(block), closed=True, facecolor=block.colour_rgb, edgecolor="black",
                             linewidth=1.0, zorder=3))
        ax.text(block.x_m, block.y_m, block.name, ha="center", va="center", fontsize=9, fontweight="bold",
                color=_label_colour(block.colour_rgb), zorder=4)
    ax.set_xlim(-ROOM_MARGIN_M, world.room_width_m + ROOM_MARGIN_M)
    ax.set_ylim(-ROOM_MARGIN_M, world.room_depth_m + ROOM_MARGIN_M)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def _draw_trajectory(ax: Axes, points_m: np.ndarray, gray: str, width_pt: float, label: str) -> None:
    ax.plot(points_m[:, 0], points_m[:, 1], color=gray, linewidth=width_pt, label=label, zorder=1)


def _place_cell_colours(place_cells: list[PlaceCell]) -> list[tuple]:
    """One colour per place cell, from its index: neighbours in recruitment order get neighbouring hues."""
    colormap = colormaps[PLACE_CELL_COLORMAP]
    highest = max(cell.index for cell in place_cells)
    return [colormap(cell.index / highest if highest > 0 else 0.0) for cell in place_cells]


def draw_place_cells(ax: Axes, place_cells: list[PlaceCell]) -> None:
    """Dots where the cells were recruited and arrows of ARROW_LENGTH_M along their learned orientations."""
    if not place_cells:
        return
    x_m = np.array([cell.x_m for cell in place_cells])
    y_m = np.array([cell.y_m for cell in place_cells])
    orientation_rad = np.array([cell.orientation_rad for cell in place_cells])
    colours = _place_cell_colours(place_cells)
    ax.quiver(x_m, y_m, ARROW_LENGTH_M * np.cos(orientation_rad), ARROW_LENGTH_M * np.sin(orientation_rad),
              color=colours, angles="xy", scale_units="xy", scale=1.0, width=0.004, zorder=5)
    ax.scatter(x_m, y_m, c=colours, s=28, edgecolors="black", linewidths=0.5, zorder=6)


def context_positions_m(contexts: list[Context], place_cells: list[PlaceCell]) -> list[tuple[float, float]]:
    """Where each context's marker goes: spread evenly on a small ring around its place cell's dot, as in Fig. 5,
    rotated so that the orientation arrow falls in the middle of a gap (a lone context sits behind the dot); a
    context of no place cell stays at its own position."""
    cell_by_index = {cell.index: cell for cell in place_cells}
    siblings: dict[int, list[int]] = {}
    for position, context in enumerate(contexts):
        siblings.setdefault(context.place_cell, []).append(position)
    positions_m = [(context.x_m, context.y_m) for context in contexts]
    for place_cell, members in siblings.items():
        if place_cell not in cell_by_index:
            continue
        cell = cell_by_index[place_cell]
        for rank, position in enumerate(members):
            angle_rad = cell.orientation_rad + 2.0 * math.pi * (rank + 0.5) / len(members)
            positions_m[position] = (cell.x_m + CONTEXT_RING_RADIUS_M * math.cos(angle_rad),
                                     cell.y_m + CONTEXT_RING_RADIUS_M * math.sin(angle_rad))
    return positions_m


def draw_contexts(ax: Axes, contexts: list[Context], place_cells: list[PlaceCell]) -> None:
    for context, (x_m, y_m) in zip(contexts, context_positions_m(contexts, place_cells)):
        role = context_role(context)
        ax.plot(x_m, y_m, linestyle="none", marker=role.marker, markersize=role.size_pt,
                markerfacecolor=role.face_colour, markeredgecolor="black", markeredgewidth=0.7, zorder=7)


def _context_legend_handles(contexts: list[Context]) -> list[Line2D]:
    """The three markers of the paper's code, each with how many contexts have it."""
    counts = {role: 0 for role in CONTEXT_ROLES}
    for context in contexts:
        counts[context_role(context)] += 1
    return [Line2D([], [], linestyle="none", marker=role.marker, markersize=role.size_pt,
                   markerfacecolor=role.face_colour, markeredgecolor="black", label=f"{role.label} ({counts[role]})")
            for role in CONTEXT_ROLES]


def _place_cell_legend_handle(place_cells: list[PlaceCell]) -> Line2D:
    return Line2D([], [], linestyle="none", marker="o", markersize=6, markerfacecolor="tab:blue",
                  markeredgecolor="black",
                  label=f"place cell + orientation ({len(place_cells)})")


def _add_index_colourbar(fig: Figure, ax: Axes, place_cells: list[PlaceCell]) -> None:
    if not place_cells:
        return
    highest = max(cell.index for cell in place_cells)
    mappable = ScalarMappable(norm=Normalize(0, max(highest, 1)), cmap=PLACE_CELL_COLORMAP)
    fig.colorbar(mappable, ax=ax, shrink=0.75, pad=0.02, ticks=MaxNLocator(integer=True),
                 label="place cell index (order of recruitment)")


def map_figure(run: RunData, include_learning: bool, title: str) -> Figure:
    """Fig. 5 (include_learning) or Fig. 6: trajectories, place cells with orientations, context markers."""
    fig = Figure(figsize=(7.5, 8.0), dpi=DPI)
    ax = fig.add_subplot()
    draw_world(ax, run.world)
    if include_learning:
        _draw_trajectory(ax, run.learning_xy_m, LEARNING_GRAY, 0.8, "learning")
        if run.corrections:
            ax.scatter([c.x_m for c in run.corrections], [c.y_m for c in run.corrections], marker="x", s=14,
                       color=CORRECTION_COLOUR, linewidths=0.8, zorder=8,
                       label=f"teacher's correction starts ({len(run.corrections)})")
    _draw_trajectory(ax, run.reproduction_xy_m, REPRODUCTION_GRAY, 1.0, "reproduction")
    draw_place_cells(ax, run.place_cells)
    draw_contexts(ax, run.contexts, run.place_cells)
    _add_index_colourbar(fig, ax, run.place_cells)
    trajectory_handles, _ = ax.get_legend_handles_labels()
    handles = trajectory_handles + [_place_cell_legend_handle(run.place_cells)] + _context_legend_handles(run.contexts)
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2, fontsize=8, frameon=False)
    ax.set_title(f"{title}\n{run.scenario}, seed {run.seed}")
    return fig


def _start_colour(basin: BasinMap, trajectory: BasinTrajectory) -> str:
    if not basin.target_block:
        return "white"
    return BASIN_REACHED_COLOUR if trajectory.reached_target else BASIN_MISSED_COLOUR


def basins_figure(run: RunData) -> Figure:
    """Fig. 7: after learning, one map per gripper state of the trajectories from a set of start positions, each
    start coloured by whether the first block it reached was the one the task wants in that gripper state."""
    fig = Figure(figsize=(15.0, 5.6), dpi=DPI, layout="constrained")
    axes = fig.subplots(1, len(BASIN_PANELS))
    for ax, (state, panel_title) in zip(axes, BASIN_PANELS):
        draw_world(ax, run.world)
        basin = run.basins[state]
        for trajectory in basin.trajectories:
            points_m = trajectory.points_m
            ax.plot(points_m[:, 0], points_m[:, 1], color=BASIN_GRAY, linewidth=0.8, zorder=1)
            ax.scatter(points_m[0, 0], points_m[0, 1], s=22, facecolors=_start_colour(basin, trajectory),
                       edgecolors="black", linewidths=0.7, zorder=2)
        if basin.target_block and basin.coverage is not None:
            reached = sum(trajectory.reached_target for trajectory in basin.trajectories)
            ax.set_title(f"{panel_title}: {reached} of {len(basin.trajectories)} starts reach {basin.target_block}")
        else:
            ax.set_title(f"{panel_title} ({len(basin.trajectories)} starts)")
    fig.suptitle("Attraction basins by gripper state (start positions: green reached the right block first, red did "
                 f"not): {run.scenario}, seed {run.seed}")
    return fig


def place_field_figure(run: RunData) -> Figure:
    """Raw activity of one place cell against distance from its learned spot, with its half-maximum radius."""
    field = run.place_field
    fig = Figure(figsize=(7.0, 4.5), dpi=DPI, layout="constrained")
    ax = fig.add_subplot()
    ax.scatter(field.distance_m, field.activity, s=8, color="tab:blue", alpha=0.6, label="measurement")
    ax.axvline(field.half_max_radius_m, color="tab:red", linestyle="--",
               label=f"half-maximum radius {field.half_max_radius_m:.2f} m")
    ax.set_xlim(left=0.0)
    ax.set_xlabel("distance from the learned spot (m)")
    ax.set_ylabel("activity")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"Place field of cell {field.cell}: half-maximum radius {field.half_max_radius_m:.2f} m\n"
                 f"{run.scenario}, seed {run.seed}")
    return fig


def figures_for(run: RunData) -> dict[str, Figure]:
    """Every figure the run's data supports, by file name; the optional ones only when their key is present."""
    figures = {
        "fig5_learning.png": map_figure(run, include_learning=True, title="Learning and reproduction (Fig. 5)"),
        "fig6_reproduction.png": map_figure(run, include_learning=False, title="Reproduction (Fig. 6)"),
    }
    if run.basins is not None:
        figures["fig7_basins.png"] = basins_figure(run)
    if run.place_field is not None:
        figures["place_field.png"] = place_field_figure(run)
    return figures


# ----------------------------------------------------------------------------------------------------------------
# Command line
# ----------------------------------------------------------------------------------------------------------------


def write_figures(figures: dict[str, Figure], out_dir: Path) -> list[Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, fig in figures.items():
        path = out_dir / name
        fig.savefig(path, bbox_inches="tight")
        paths.append(path)
    return paths


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(prog="leash_plot",
                                     description="Draw the paper's figures from a SIL run's data file or from a "
                                                 "telemetry recording.")
    parser.add_argument("run_data", type=Path, nargs="?", help="the run's data file (JSON, see docs/figures.md)")
    parser.add_argument("--recording", type=Path, help="a leash_telemetry record file instead of a run's data file")
    parser.add_argument("--world", type=Path, help="with --recording: the world file the simulator ran")
    parser.add_argument("--scenario", choices=SCENARIOS, help="with --recording: the scenario it ran")
    parser.add_argument("--seed", type=int, default=0, help="with --recording: its seed, for the titles")
    parser.add_argument("--reproduction-after-s", type=float,
                        help="with --recording: simulated time at which reproduction started (none: all learning)")
    parser.add_argument("--out", type=Path, required=True, help="folder for the PNG figures (created if missing)")
    args = parser.parse_args(argv)
    if (args.run_data is None) == (args.recording is None):
        parser.error("give either a run's data file or --recording")
    if args.recording is not None and (args.world is None or args.scenario is None):
        parser.error("--recording needs --world and --scenario")
    try:
        if args.recording is not None:
            run = parse_run_data(run_data_from_recording(args.recording, args.world, args.scenario, args.seed,
                                                         args.reproduction_after_s))
        else:
            run = load_run_data(args.run_data)
    except (RunDataError, RecordingError) as error:
        print(f"leash_plot: error: {error}", file=sys.stderr)
        return 2
    try:
        paths = write_figures(figures_for(run), args.out)
    except OSError as error:
        print(f"leash_plot: error: cannot write figures to '{args.out}': {error}", file=sys.stderr)
        return 1
    for path in paths:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
