#!/usr/bin/env python3
"""Checks that every folder of Fourveo includes and links only what docs/architecture.md allows.

    tools/check-layers.py [--build build/default] [--table docs/architecture.md]

The layer table of docs/architecture.md (between its `layers: begin` and `layers: end` lines)
gives each folder its targets and what it uses. What a folder may use is its row's list and,
in turn, what those rows list. Checked:

- every `#include` in the folder's sources and headers (the folder of a nested row, such as
  plugins/shapes/core inside plugins/shapes, belongs to that row): a Fourveo header
  (<fourveo/NAME/...>) must be the folder's own or of a library it may use; a Qt header must be of
  a Qt module it may use (the module is the folder of the installed header); an Eigen header
  needs Eigen;
- with --build, the link line of each target in build.ninja: every Fourveo library on it, and
  every Qt module of the ones that mark a layer (Gui, Widgets, Svg, Qt3D), must be allowed.
  Other Qt libraries (OpenGL, Concurrent, ...) come with the modules that need them.

Prints each violation as `file:line: what` and exits 1; prints a summary and exits 0 otherwise.
"""

import argparse
import os
import re
import sys
from pathlib import Path

QT_INCLUDE_DIRS = ["/usr/include/x86_64-linux-gnu/qt6", "/usr/include/qt6"]
LAYER_MARKING_QT = {"QtGui", "QtWidgets", "QtSvg", "Qt3DCore", "Qt3DRender", "Qt3DExtras", "Qt3DInput"}
SOURCE_SUFFIXES = {".h", ".hpp", ".cpp", ".cc"}


def read_table(path):
    """[(folder, [targets], [uses], line)] from the table between the layer markers."""
    rows, inside = [], False
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        if "layers: begin" in line:
            inside = True
            continue
        if "layers: end" in line:
            break
        if not inside or not line.startswith("|") or line.startswith("|---"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells[0] == "folder":
            continue
        names = lambda cell: [n.strip(" `") for n in cell.split(",") if n.strip(" `")]
        rows.append((cells[0].strip("`"), names(cells[1]), names(cells[2]), number))
    if not rows:
        sys.exit(f"{path}: no layer table between 'layers: begin' and 'layers: end'")
    return rows


def allowed_uses(rows):
    """folder -> every name its row reaches (its targets, its uses, and theirs in turn)."""
    by_target = {}
    for folder, targets, uses, _ in rows:
        for target in targets:
            by_target[target] = (targets, uses)
    allowed = {}
    for folder, targets, uses, _ in rows:
        reached, todo = set(targets), list(uses)
        while todo:
            name = todo.pop()
            if name in reached:
                continue
            reached.add(name)
            if name in by_target:
                todo.extend(by_target[name][0] + by_target[name][1])
        allowed[folder] = reached
    return allowed


def qt_header_modules():
    """Qt header name (QWidget, qwidget.h) -> the modules (QtWidgets) that have it, from the
    installed headers. Some names are in several modules (QAction: QtGui and Qt3DInput)."""
    modules = {}
    for root in QT_INCLUDE_DIRS:
        if not os.path.isdir(root):
            continue
        for module in os.listdir(root):
            folder = os.path.join(root, module)
            if module.startswith("Qt") and os.path.isdir(folder):
                for header in os.listdir(folder):
                    modules.setdefault(header, set()).add(module)
        break
    return modules


def fourveo_header_owners(source, rows):
    """'fourveo/shapes/shapes.h' -> the target of the row whose include/ folder has it."""
    folders = [row[0] for row in rows]
    first_target = {row[0]: row[1][0] for row in rows if row[1]}
    owners = {}
    for folder in folders:
        for include_dir in (source / folder).rglob("include"):
            owner = folder_of(include_dir.relative_to(source).as_posix(), folders)
            if not include_dir.is_dir() or owner not in first_target:
                continue
            for header in include_dir.rglob("*"):
                if header.is_file():
                    owners[header.relative_to(include_dir).as_posix()] = first_target[owner]
    return owners


def folder_of(path, folders):
    """The longest table folder that holds path (relative to the source root), or None."""
    best = None
    for folder in folders:
        if path == folder or path.startswith(folder + "/"):
            if best is None or len(folder) > len(best):
                best = folder
    return best


def check_includes(source, rows, allowed, problems):
    folders = [row[0] for row in rows]
    own = {row[0]: set(row[1]) for row in rows}
    headers = fourveo_header_owners(source, rows)
    qt_modules = qt_header_modules()
    include = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')
    count = 0
    for folder in folders:
        for path in sorted((source / folder).rglob("*")):
            relative = path.relative_to(source).as_posix()
            if path.suffix not in SOURCE_SUFFIXES or folder_of(relative, folders) != folder:
                continue
            for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                match = include.match(line)
                if not match:
                    continue
                count += 1
                name = match.group(1)
                parts = name.split("/")
                needed = set()  # the include is allowed if the folder may use one of these
                if parts[0] == "fourveo" and name in headers:
                    needed = {headers[name]}
                elif parts[0] in ("Eigen", "unsupported"):
                    needed = {"Eigen"}
                elif parts[0].startswith("Qt") and len(parts) > 1:
                    needed = {parts[0]}
                elif re.fullmatch(r"Q[A-Za-z0-9]+", name) and name in qt_modules:
                    needed = qt_modules[name]
                elif parts[0] == "tiny_obj_loader.h":
                    needed = {"tinyobjloader"}
                if needed and not needed & (allowed[folder] | own[folder]):
                    problems.append(
                        f"{relative}:{number}: includes <{name}> ({' or '.join(sorted(needed))}), "
                        f"which {folder} may not use (docs/architecture.md, layers)"
                    )
    return count


def link_lines(build):
    """target -> the libraries on its link line, from build.ninja."""
    lines, current = {}, None
    # build OUT: CXX_SHARED_LIBRARY_LINKER__<target>_<configuration> objects | libraries
    rule = re.compile(r"^build [^:]+: CXX_(?:SHARED_LIBRARY|EXECUTABLE|MODULE_LIBRARY)_LINKER__(\S+) ")
    for line in (build / "build.ninja").read_text().splitlines():
        match = rule.match(line)
        if match:
            current = match.group(1).rsplit("_", 1)[0]
            lines[current] = line.split("|", 1)[1] if "|" in line else ""
        elif current and line.startswith("  LINK_LIBRARIES = "):
            lines[current] += " " + line
            current = None
        elif not line.startswith("  "):
            current = None
    return lines


def check_links(build, rows, allowed, problems):
    lines = link_lines(build)
    checked = 0
    for folder, targets, _, number in rows:
        for target in targets:
            if target not in lines:
                continue  # a static library has no link line; its users' lines are checked
            checked += 1
            used = set()
            for library in re.findall(r"lib(fourveo_\w+?)\.so", lines[target]):
                used.add(library)
            for module in re.findall(r"libQt6(\w+?)\.so", lines[target]):
                used.add("Qt" + module)
            for name in sorted(used):
                if name in targets:
                    continue
                if (name.startswith("fourveo_") or name in LAYER_MARKING_QT) and name not in allowed[folder]:
                    problems.append(
                        f"build.ninja: {target} links {name}, which {folder} may not use "
                        f"(docs/architecture.md:{number})"
                    )
    return checked


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--source", type=Path, default=Path(__file__).resolve().parent.parent)
    parser.add_argument("--table", type=Path, help="default: SOURCE/docs/architecture.md")
    parser.add_argument("--build", type=Path, help="a Ninja build folder, to check link lines")
    args = parser.parse_args()
    source = args.source.resolve()
    rows = read_table(args.table or source / "docs/architecture.md")
    for folder, _, _, number in rows:
        if not (source / folder).is_dir():
            sys.exit(f"docs/architecture.md:{number}: {folder} is not a folder of the source tree")
    allowed = allowed_uses(rows)
    problems = []
    includes = check_includes(source, rows, allowed, problems)
    links = check_links(args.build.resolve(), rows, allowed, problems) if args.build else 0
    if problems:
        for problem in problems:
            print("check-layers: " + problem, file=sys.stderr)
        return 1
    print(f"check-layers: {includes} includes in {len(rows)} folders and {links} link lines "
          f"follow docs/architecture.md")
    return 0


if __name__ == "__main__":
    sys.exit(main())
