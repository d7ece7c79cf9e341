"""Tests of host/plots/leash_plot.py: run as the simulator will run it (a subprocess on a run-data file), check the
figures it writes and the errors it gives for bad input.

    /usr/bin/python3 -m unittest -v test_leash_plot      (from this folder; ctest sets LEASH_PLOT)
"""

from __future__ import annotations

import copy
import importlib.util
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

TOOL = Path(os.environ.get("LEASH_PLOT", Path(__file__).resolve().parents[3] / "host" / "plots" / "leash_plot.py"))

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
MIN_FIGURE_BYTES = 10_000
MAP_FIGURES = ("fig5_learning.png", "fig6_reproduction.png")
ALL_FIGURES = MAP_FIGURES + ("fig7_basins.png", "place_field.png")


def _loop_m(centre_x_m: float, centre_y_m: float, radius_m: float, samples: int, laps: int) -> list[list[float]]:
    """A counter-clockwise circle driven `laps` times, a stand-in for a learned circuit."""
    angles_rad = [2 * math.pi * k / samples for k in range(samples * laps + 1)]
    return [[centre_x_m + radius_m * math.cos(angle), centre_y_m + radius_m * math.sin(angle)] for angle in angles_rad]


def _straight_m(start_m: tuple[float, float], goal_m: tuple[float, float], samples: int) -> list[list[float]]:
    return [[start_m[0] + (goal_m[0] - start_m[0]) * k / samples, start_m[1] + (goal_m[1] - start_m[1]) * k / samples]
            for k in range(samples + 1)]


def _block(name: str, x_m: float, y_m: float, size_x_m: float, size_y_m: float, yaw_rad: float,
           colour: list[int]) -> dict:
    return {"name": name, "x_m": x_m, "y_m": y_m, "size_x_m": size_x_m, "size_y_m": size_y_m, "yaw_rad": yaw_rad,
            "colour": colour}


def synthetic_run(with_basins: bool = True, with_place_field: bool = True) -> dict:
    """A small pick-and-place run in the documented format, with one context of each of the paper's three kinds."""
    place_cells = []
    for index in range(12):
        angle_rad = 2 * math.pi * index / 12
        place_cells.append({"index": index, "x_m": 3.0 + 2.0 * math.cos(angle_rad),
                            "y_m": 3.0 + 2.0 * math.sin(angle_rad),
                            "orientation_rad": (angle_rad + math.pi / 2) % (2 * math.pi)})
    contexts = [
        {"index": 0, "x_m": 4.9, "y_m": 3.1, "place_cell": 0, "inhibits": 0, "changed_winner_steps": 0},
        {"index": 1, "x_m": 5.0, "y_m": 2.9, "place_cell": 0, "inhibits": 2, "changed_winner_steps": 0},
        {"index": 2, "x_m": 3.1, "y_m": 5.0, "place_cell": 3, "inhibits": 1, "changed_winner_steps": 40},
        {"index": 3, "x_m": 1.0, "y_m": 1.0, "place_cell": -1, "inhibits": 0, "changed_winner_steps": 0},
    ]
    run = {
        "scenario": "pick-and-place",
        "seed": 1,
        "world": {"room_width_m": 6.0, "room_depth_m": 6.0, "blocks": [
            _block("P", 3.0, 5.4, 0.3, 0.3, 0.0, [255, 255, 255]),
            _block("A", 0.6, 3.0, 0.3, 0.5, 0.3, [220, 30, 30]),
            _block("B", 5.2, 0.7, 0.4, 0.3, 0.0, [30, 60, 220]),
        ]},
        "place_cells": place_cells,
        "contexts": contexts,
        "trajectories": {"learning": _loop_m(3.0, 3.0, 2.1, 200, 3), "reproduction": _loop_m(3.0, 3.0, 1.9, 200, 2)},
    }
    if with_basins:
        starts_m = [(0.5 + 1.0 * i, 0.5 + 1.0 * j) for i in range(6) for j in range(6)]
        run["basins"] = {}
        for state, target, goal_m in (("open", "P", (3.0, 5.1)), ("small", "A", (0.9, 3.0)), ("big", "B", (5.2, 1.0))):
            # The starts of the first column go to B whatever the gripper holds: a wrong basin for open and small.
            trajectories = [{"points": _straight_m(start_m, goal_m if start_m[0] > 1.0 else (5.2, 1.0), 30),
                             "first_block": target if start_m[0] > 1.0 else "B",
                             "reached_target": start_m[0] > 1.0 or target == "B"} for start_m in starts_m]
            reached = sum(trajectory["reached_target"] for trajectory in trajectories)
            run["basins"][state] = {"target_block": target, "coverage": reached / len(trajectories),
                                    "trajectories": trajectories}
    if with_place_field:
        distance_m = [0.02 * k for k in range(150)]
        run["place_field"] = {"cell": 3, "distance_m": distance_m,
                              "activity": [math.exp(-(d / 0.68) ** 2) for d in distance_m], "half_max_radius_m": 0.566}
    return run


def png_size_px(path: Path) -> tuple[int, int]:
    """Width and height from the IHDR chunk, which a valid PNG has right after its magic bytes."""
    header = path.read_bytes()[:24]
    return struct.unpack(">II", header[16:24])


def load_tool_module():
    """The tool as a module, to test the paper's marker code directly rather than through pixels."""
    sys.path.insert(0, str(TOOL.parent))  # where a script finds its sibling modules (recording.py)
    spec = importlib.util.spec_from_file_location("leash_plot", TOOL)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there while the file executes
    spec.loader.exec_module(module)
    return module


class ToolCase(unittest.TestCase):
    def setUp(self) -> None:
        self._temp = tempfile.TemporaryDirectory()
        self.addCleanup(self._temp.cleanup)
        self.temp_dir = Path(self._temp.name)
        self.out_dir = self.temp_dir / "figures" / "run1"

    def run_tool_on_text(self, text: str) -> subprocess.CompletedProcess:
        run_path = self.temp_dir / "run.json"
        run_path.write_text(text, encoding="utf-8")
        return self.run_tool(run_path)

    def run_tool(self, run_path: Path) -> subprocess.CompletedProcess:
        environment = dict(os.environ, MPLCONFIGDIR=str(self.temp_dir / "mplconfig"))
        return subprocess.run([sys.executable, str(TOOL), str(run_path), "--out", str(self.out_dir)],
                              capture_output=True, text=True, env=environment, timeout=120, check=False)

    def assert_bad_input(self, result: subprocess.CompletedProcess, *fragments: str) -> None:
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertNotIn("Traceback", result.stderr)
        for fragment in fragments:
            self.assertIn(fragment, result.stderr)
        self.assertFalse(self.out_dir.exists(), "nothing is written for bad input")


class WritesFigures(ToolCase):
    def assert_valid_figure(self, path: Path) -> None:
        self.assertTrue(path.is_file(), f"{path.name} is missing")
        self.assertEqual(path.read_bytes()[:8], PNG_MAGIC, f"{path.name} is not a PNG")
        self.assertGreater(path.stat().st_size, MIN_FIGURE_BYTES, f"{path.name} is suspiciously small")

    def test_full_run_writes_every_figure_and_prints_their_paths(self) -> None:
        result = self.run_tool_on_text(json.dumps(synthetic_run()))
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in ALL_FIGURES:
            self.assert_valid_figure(self.out_dir / name)
        self.assertEqual(sorted(result.stdout.split()), sorted(str(self.out_dir / name) for name in ALL_FIGURES))

    def test_basins_figure_has_three_panels_side_by_side(self) -> None:
        self.assertEqual(self.run_tool_on_text(json.dumps(synthetic_run())).returncode, 0)
        width_px, height_px = png_size_px(self.out_dir / "fig7_basins.png")
        self.assertGreater(width_px, 2 * height_px)

    def test_basin_coverage_and_each_start_outcome_are_read(self) -> None:
        parsed = load_tool_module().parse_run_data(synthetic_run())
        self.assertAlmostEqual(parsed.basins["open"].coverage, 30 / 36)
        self.assertAlmostEqual(parsed.basins["big"].coverage, 1.0)
        self.assertEqual(parsed.basins["small"].target_block, "A")
        missed = [t for t in parsed.basins["small"].trajectories if not t.reached_target]
        self.assertEqual(len(missed), 6)
        self.assertEqual({t.first_block for t in missed}, {"B"})

    def test_optional_figures_are_absent_without_their_keys(self) -> None:
        run = synthetic_run(with_basins=False, with_place_field=False)
        run["scenario"] = "circuit"
        result = self.run_tool_on_text(json.dumps(run))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(sorted(path.name for path in self.out_dir.iterdir()), sorted(MAP_FIGURES))
        for name in MAP_FIGURES:
            self.assert_valid_figure(self.out_dir / name)

    def test_corrections_are_read_and_drawn_when_present(self) -> None:
        run = synthetic_run()
        run["corrections"] = [{"round": 1, "x_m": 2.0, "y_m": 4.5, "object": "small", "phase": "to_drop"},
                              {"round": 3, "x_m": 4.1, "y_m": 1.9, "object": "big", "phase": "to_return"}]
        result = self.run_tool_on_text(json.dumps(run))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assert_valid_figure(self.out_dir / "fig5_learning.png")
        parsed = load_tool_module().parse_run_data(run)
        self.assertEqual([(c.round, c.x_m, c.y_m) for c in parsed.corrections], [(1, 2.0, 4.5), (3, 4.1, 1.9)])
        self.assertIsNone(load_tool_module().parse_run_data(synthetic_run()).corrections)

    def test_empty_run_still_draws_the_room(self) -> None:
        run = synthetic_run(with_basins=False, with_place_field=False)
        run.update(place_cells=[], contexts=[], trajectories={"learning": [], "reproduction": []})
        result = self.run_tool_on_text(json.dumps(run))
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(sorted(path.name for path in self.out_dir.iterdir()), sorted(MAP_FIGURES))


class RejectsBadInput(ToolCase):
    def run_with(self, edit) -> subprocess.CompletedProcess:
        run = copy.deepcopy(synthetic_run())
        edit(run)
        return self.run_tool_on_text(json.dumps(run))

    def test_missing_file(self) -> None:
        missing = self.temp_dir / "no-such-run.json"
        self.assert_bad_input(self.run_tool(missing), str(missing))

    def test_malformed_json_names_the_line(self) -> None:
        result = self.run_tool_on_text('{\n  "scenario": "circuit",\n  "seed": ,\n}')
        self.assert_bad_input(result, "not valid JSON", "line 3")

    def test_missing_top_level_key(self) -> None:
        self.assert_bad_input(self.run_with(lambda run: run.pop("world")), "missing key 'world'")

    def test_missing_nested_key(self) -> None:
        result = self.run_with(lambda run: run["contexts"][1].pop("inhibits"))
        self.assert_bad_input(result, "missing key 'contexts[1].inhibits'")

    def test_correction_without_a_coordinate(self) -> None:
        def edit(run):
            run["corrections"] = [{"round": 1, "x_m": 2.0}]
        self.assert_bad_input(self.run_with(edit), "missing key 'corrections[0].y_m'")

    def test_missing_basin_panel(self) -> None:
        self.assert_bad_input(self.run_with(lambda run: run["basins"].pop("small")), "missing key 'basins.small'")

    def test_basin_coverage_outside_zero_one(self) -> None:
        def edit(run):
            run["basins"]["big"]["coverage"] = 1.5
        self.assert_bad_input(self.run_with(edit), "basins.big.coverage", "[0, 1]")

    def test_basin_outcome_must_be_a_boolean(self) -> None:
        def edit(run):
            run["basins"]["open"]["trajectories"][3]["reached_target"] = "yes"
        self.assert_bad_input(self.run_with(edit), "basins.open.trajectories[3].reached_target", "true or false")

    def test_wrong_type_names_the_key(self) -> None:
        def edit(run):
            run["place_cells"][2]["x_m"] = "left"
        self.assert_bad_input(self.run_with(edit), "place_cells[2].x_m", "number")

    def test_point_needs_two_coordinates(self) -> None:
        def edit(run):
            run["trajectories"]["reproduction"][5] = [1.0]
        self.assert_bad_input(self.run_with(edit), "trajectories.reproduction[5]")

    def test_colour_channel_out_of_range(self) -> None:
        def edit(run):
            run["world"]["blocks"][1]["colour"] = [300, 0, 0]
        self.assert_bad_input(self.run_with(edit), "world.blocks[1].colour[0]")

    def test_unknown_scenario(self) -> None:
        def edit(run):
            run["scenario"] = "fetch"
        self.assert_bad_input(self.run_with(edit), "scenario", "pick-and-place")

    def test_context_of_an_unknown_place_cell(self) -> None:
        def edit(run):
            run["contexts"][0]["place_cell"] = 99
        self.assert_bad_input(self.run_with(edit), "contexts[0].place_cell", "99")

    def test_indices_must_be_unique(self) -> None:
        def edit(run):
            run["place_cells"][4]["index"] = 2
        self.assert_bad_input(self.run_with(edit), "place_cells[4].index", "twice")

    def test_place_field_lengths_must_match(self) -> None:
        self.assert_bad_input(self.run_with(lambda run: run["place_field"]["activity"].pop()), "place_field.activity")


class ContextMarkers(unittest.TestCase):
    """The paper's code (Fig. 5 caption): circle = inhibits nothing, square = inhibits but never changed the
    winner, star = used."""

    @classmethod
    def setUpClass(cls) -> None:
        cls.tool = load_tool_module()

    def role(self, inhibits: int, changed_winner_steps: int):
        context = self.tool.Context(index=0, x_m=0.0, y_m=0.0, place_cell=0, inhibits=inhibits,
                                    changed_winner_steps=changed_winner_steps)
        return self.tool.context_role(context).marker

    def test_circle_square_star(self) -> None:
        self.assertEqual(self.role(inhibits=0, changed_winner_steps=0), "o")
        self.assertEqual(self.role(inhibits=3, changed_winner_steps=0), "s")
        self.assertEqual(self.role(inhibits=3, changed_winner_steps=7), "*")

    def test_a_context_that_changed_the_winner_is_used_even_if_it_inhibits_nothing_at_the_end(self) -> None:
        self.assertEqual(self.role(inhibits=0, changed_winner_steps=1), "*")

    def test_a_context_on_an_obstacle_that_changed_the_winner_is_a_red_star(self) -> None:
        used = self.tool.Context(index=0, x_m=0.0, y_m=0.0, place_cell=0, inhibits=1, changed_winner_steps=4,
                                 obstacle_ahead=True)
        self.assertEqual(self.tool.context_role(used), self.tool.CONTEXT_USED_ON_OBSTACLE)
        idle = self.tool.Context(index=0, x_m=0.0, y_m=0.0, place_cell=0, inhibits=0, changed_winner_steps=0,
                                 obstacle_ahead=True)
        self.assertEqual(self.tool.context_role(idle).marker, "o")

    def test_contexts_of_one_place_cell_are_spread_around_its_dot(self) -> None:
        cell = self.tool.PlaceCell(index=4, x_m=2.0, y_m=3.0, orientation_rad=0.0)
        contexts = [self.tool.Context(index=i, x_m=9.0, y_m=9.0, place_cell=4, inhibits=0, changed_winner_steps=0)
                    for i in range(3)]
        positions_m = self.tool.context_positions_m(contexts, [cell])
        self.assertEqual(len(set(positions_m)), 3)
        for x_m, y_m in positions_m:
            self.assertAlmostEqual(math.hypot(x_m - 2.0, y_m - 3.0), self.tool.CONTEXT_RING_RADIUS_M)

    def test_a_lone_context_sits_behind_the_dot_clear_of_the_orientation_arrow(self) -> None:
        cell = self.tool.PlaceCell(index=0, x_m=2.0, y_m=3.0, orientation_rad=math.pi / 2)
        context = self.tool.Context(index=0, x_m=9.0, y_m=9.0, place_cell=0, inhibits=0, changed_winner_steps=0)
        [(x_m, y_m)] = self.tool.context_positions_m([context], [cell])
        self.assertAlmostEqual(x_m, 2.0)
        self.assertLess(y_m, 3.0)

    def test_a_context_of_no_place_cell_stays_where_it_was_recruited(self) -> None:
        context = self.tool.Context(index=0, x_m=1.5, y_m=2.5, place_cell=-1, inhibits=0, changed_winner_steps=0)
        self.assertEqual(self.tool.context_positions_m([context], []), [(1.5, 2.5)])


if __name__ == "__main__":
    unittest.main()
