"""The .msg files of host/telemetry/msg/leash_msgs/ declare the same fields, in the same order and of the same types, as the
leash_msgs structs of host/telemetry/idl/leash_types.idl: a ROS 2 workspace built from them reads the wire.

    check_msg_files.py IDL_FILE MSG_FOLDER     (exit 0: equal; 1: a difference, printed)
"""
import pathlib
import re
import sys

IDL_TO_MSG = {
    "unsigned long long": "uint64",
    "unsigned long": "uint32",
    "long": "int32",
    "float": "float32",
    "double": "float64",
    "boolean": "bool",
    "octet": "uint8",
    "std_msgs::msg::dds_::Header_": "std_msgs/Header",
}


def idl_structs(text):
    """{Name: [(field, msg type)]} of every struct in the text (comments removed)."""
    text = re.sub(r"//[^\n]*", "", text)
    structs = {}
    for name, body in re.findall(r"struct\s+(\w+)_\s*\{(.*?)\};", text, re.S):
        fields = []
        for declaration in body.split(";"):
            declaration = " ".join(declaration.split())
            if not declaration:
                continue
            bounded = re.fullmatch(r"sequence<(\w+),\s*(\d+)>\s+(\w+)", declaration)
            if bounded:
                fields.append((bounded.group(3), f"{IDL_TO_MSG[bounded.group(1)]}[<={bounded.group(2)}]"))
                continue
            idl_type, field = declaration.rsplit(" ", 1)
            fields.append((field, IDL_TO_MSG[idl_type]))
        structs[name] = fields
    return structs


def msg_fields(text):
    fields = []
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            msg_type, field = line.split()[:2]
            fields.append((field, msg_type))
    return fields


def main():
    idl = pathlib.Path(sys.argv[1]).read_text()
    folder = pathlib.Path(sys.argv[2])
    structs = idl_structs(idl)
    failures = []
    msg_files = sorted(folder.glob("*.msg"))
    if sorted(path.stem for path in msg_files) != sorted(structs):
        failures.append(f"messages {sorted(path.stem for path in msg_files)} != IDL structs {sorted(structs)}")
    for path in msg_files:
        if path.stem in structs and msg_fields(path.read_text()) != structs[path.stem]:
            failures.append(f"{path.name}: {msg_fields(path.read_text())} != IDL {structs[path.stem]}")
    for failure in failures:
        print(failure)
    print(f"{len(msg_files)} .msg files checked against {len(structs)} IDL structs")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
