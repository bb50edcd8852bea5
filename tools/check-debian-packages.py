#!/usr/bin/env python3
"""Checks that deps/debian-packages.txt installs everything the build reads, and nothing more.

Run after a build (./studio.sh test runs it through CTest, label `packages`):

    tools/check-debian-packages.py --build build/default [--packages deps/debian-packages.txt]

A bare Debian machine has only what the list installs and what those packages depend on. So
every file from outside the checkout that the build read must belong to a package that the list
reaches through Depends and Pre-Depends alone: apt installs Recommends by default, but studio.sh
installs with --no-install-recommends, and a user may have turned them off. The files are:

- the configure step's inputs: every CMake file it read (the Ninja generator lists them as the
  inputs of build.ninja) and the programs and files it found (absolute paths in CMakeCache.txt);
- every header the compiler read (`ninja -t deps`, the compiler's dependency files);
- every program the build ran and every library it linked (absolute paths and -l flags in
  `ninja -t commands`, and the moc/rcc/uic that CMake's autogen runs).

And every listed package must be needed: some file above comes from it, or from a package it
depends on that no other listed package brings in. A package the build does not read (a test's X server, the GL driver, a tool the tests
run) says why it is listed in a comment on its own line: `xvfb  # the GL tests' X server`.

On a failure it prints the file, the package that owns it and the line to add, and exits 1.
It reads dpkg's database directly and runs in about a second.
"""

import argparse
import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

DPKG_INFO = Path("/var/lib/dpkg/info")


def parse_package_list(path):
    """[(name, line number, reason or None)] from the list: one package a line, '#' comments."""
    packages = []
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        text, _, comment = line.partition("#")
        name = text.strip()
        if not name:
            continue
        if not re.fullmatch(r"[a-z0-9][a-z0-9+.-]+", name):
            sys.exit(f"{path}:{number}: '{name}' is not a Debian package name")
        packages.append((name, number, comment.strip() or None))
    return packages


def file_owners():
    """path -> set of packages, from dpkg's file lists (much faster than one dpkg -S a file)."""
    owners = {}
    for listing in DPKG_INFO.glob("*.list"):
        package = listing.name[: -len(".list")].split(":")[0]
        with open(listing, encoding="utf-8", errors="surrogateescape") as f:
            for line in f:
                owners.setdefault(line.rstrip("\n"), set()).add(package)
    return owners


def path_variants(path):
    """The names dpkg may list a file under: as given and resolved, with and without /usr
    (Debian 12 merges /lib into /usr/lib, but packages still list /lib/... paths)."""
    names = {path, os.path.realpath(path)}
    # Each parent folder resolved in turn: /usr/lib/x86_64-linux-gnu/libGL.so may be listed
    # under a folder that is itself a symbolic link.
    names.add(os.path.join(os.path.realpath(os.path.dirname(path)), os.path.basename(path)))
    for name in list(names):
        for usr in ("/usr/lib/", "/usr/bin/", "/usr/sbin/"):
            if name.startswith(usr):
                names.add(name[len("/usr") :])
        for root in ("/lib/", "/bin/", "/sbin/", "/lib64/"):
            if name.startswith(root):
                names.add("/usr" + name)
    return names


def owners_of(path, owners):
    found = set()
    for name in path_variants(path):
        found |= owners.get(name, set())
    return found


def installed_packages():
    """name -> (depends groups, provides, essential) for every installed package. A group is the list of
    alternatives of one Depends or Pre-Depends entry, without versions or architectures."""
    output = subprocess.run(
        ["dpkg-query", "-W", "-f=${Package}\t${db:Status-Status}\t${Essential}\t${Pre-Depends}\t${Depends}\t${Provides}\n"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    packages = {}

    def names(field):
        return [re.sub(r"\s*\(.*?\)|:\w+", "", item).strip() for item in field.split("|")]

    for line in output.splitlines():
        name, status, essential, predepends, depends, provides = (line.split("\t") + [""] * 6)[:6]
        if status != "installed":
            continue
        groups = [names(g) for g in ",".join(x for x in (predepends, depends) if x).split(",") if g.strip()]
        provided = [n for n in names(provides.replace(",", "|")) if n]
        packages[name] = (groups, provided, essential == "yes")
    return packages


def closure(roots, packages):
    """Every installed package that the roots reach through Depends and Pre-Depends. Of a group
    of alternatives the first installed one counts (apt installs the first it can)."""
    providers = {}
    for name, (_, provides, _) in packages.items():
        for virtual in provides:
            providers.setdefault(virtual, []).append(name)
    reached, todo = set(), [r for r in roots if r in packages]
    while todo:
        name = todo.pop()
        if name in reached:
            continue
        reached.add(name)
        for group in packages[name][0]:
            for alternative in group:
                chosen = [alternative] if alternative in packages else providers.get(alternative, [])
                if chosen:
                    todo.extend(chosen)
                    break
    return reached


def ninja(build, *tool):
    return subprocess.run(
        ["ninja", "-C", str(build), "-t", *tool], check=True, capture_output=True, text=True
    ).stdout


def files_the_build_read(build):
    """{absolute path: what read it} for the configure step, the compiler and the tools."""
    files = {}

    def add(path, why):
        if path.startswith("/") and os.path.isfile(path):
            files.setdefault(os.path.normpath(path), why)

    # The configure step: build.ninja's inputs are every CMake file that configure read.
    for line in (build / "build.ninja").read_text().splitlines():
        if line.startswith("build build.ninja: RERUN_CMAKE"):
            for path in line.replace("$ ", "\0").split():
                add(path.replace("\0", " "), "the configure step")
    # Programs that configure found and may run (compiler, ccache, pkg-config). Libraries and
    # headers it found count only where the compiler or the linker read them (below): finding
    # an optional one (FindOpenGL's GLU) is not needing it.
    for line in (build / "CMakeCache.txt").read_text().splitlines():
        match = re.match(r"^[A-Za-z0-9_.+-]+:(FILEPATH|PATH|STRING|INTERNAL)=(/.*)$", line)
        if match:
            for path in match.group(2).split(";"):
                if os.access(path, os.X_OK) and not re.search(r"\.so(\.|$)", path):
                    add(path, "the configure step (CMakeCache.txt)")
    # Headers, from the compilers' dependency files.
    for line in ninja(build, "deps").splitlines():
        if line.startswith("    "):
            path = line.strip()
            add(path if path.startswith("/") else str(build / path), "the compiler")
    # Programs run and libraries linked.
    search_dirs = linker_search_dirs()
    for command in ninja(build, "commands").splitlines():
        try:
            words = shlex.split(command)
        except ValueError:
            words = command.split()
        for word in words:
            if word.startswith("/"):
                add(word, "a build command")
            elif word.startswith("-D") and "=/" in word:  # a program handed to a cmake -P script
                add(word.split("=", 1)[1], "a build command")
            elif word.startswith("-l") and len(word) > 2:
                for folder in search_dirs:
                    for suffix in (".so", ".a"):
                        candidate = os.path.join(folder, "lib" + word[2:] + suffix)
                        if os.path.exists(candidate):
                            add(candidate, "the linker")
                            break
                    else:
                        continue
                    break
    # The Qt tools that CMake's autogen runs (their paths are in its info files, not in ninja).
    for info in build.rglob("AutogenInfo.json"):
        data = json.loads(info.read_text())
        for key in ("MOC_EXECUTABLE", "UIC_EXECUTABLE", "RCC_EXECUTABLE"):
            if data.get(key):
                add(data[key], "CMake's autogen")
    return files


def linker_search_dirs():
    output = subprocess.run(["c++", "-print-search-dirs"], capture_output=True, text=True).stdout
    for line in output.splitlines():
        if line.startswith("libraries: ="):
            return [os.path.normpath(d) for d in line[len("libraries: =") :].split(":") if d]
    return ["/usr/lib/x86_64-linux-gnu", "/usr/lib"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", required=True, type=Path, help="the Ninja build folder")
    parser.add_argument("--source", type=Path, default=Path(__file__).resolve().parent.parent)
    parser.add_argument("--packages", type=Path, help="the package list (deps/debian-packages.txt)")
    args = parser.parse_args()
    source = args.source.resolve()
    build = args.build.resolve()
    list_path = args.packages or source / "deps/debian-packages.txt"

    listed = parse_package_list(list_path)
    packages = installed_packages()
    problems = []
    for name, number, _ in listed:
        if name not in packages:
            problems.append(f"{list_path}:{number}: {name} is listed but not installed (run ./studio.sh)")

    owners = file_owners()
    # Essential packages are on every Debian system (debootstrap's minbase has them).
    essential = [name for name, (_, _, is_essential) in packages.items() if is_essential]
    reached = closure([name for name, _, _ in listed] + essential, packages)
    used = {}  # package -> a file of it that the build read
    missing = {}  # package -> [(file, why)]
    outside = set()
    for path, why in sorted(files_the_build_read(build).items()):
        if path.startswith(str(source) + "/") or path.startswith(str(build) + "/"):
            continue
        found = owners_of(path, owners)
        if not found:
            outside.add((path, why))
            continue
        for package in found:
            used.setdefault(package, path)
        if not found & reached:
            missing.setdefault(min(found), []).append((path, why))

    for package, read in sorted(missing.items()):
        # A CMake file the configure step read says most about why the package is needed.
        path, why = min(read, key=lambda r: (not r[1].startswith("the configure step"), r[0]))
        more = f" (and {len(read) - 1} more of its files)" if len(read) > 1 else ""
        problems.append(
            f"{path}, read by {why}{more}, belongs to the package {package}, which "
            f"{list_path.name} does not reach through Depends or Pre-Depends: add the line "
            f"'{package}' to {list_path}"
        )
    for path, why in sorted(outside):
        problems.append(
            f"{path}, read by {why}, belongs to no Debian package (installed by hand?): a bare "
            f"machine does not have it"
        )
    for name, number, reason in listed:
        if reason is not None or name not in packages:
            continue
        # Needed: it owns a file the build read, or it brings in a package whose files the
        # build read that no other listed package brings in (build-essential's compiler).
        others = closure([n for n, _, _ in listed if n != name] + essential, packages)
        if name not in used and not (closure([name], packages) - others) & used.keys():
            problems.append(
                f"{list_path}:{number}: nothing the build reads comes from {name} or the packages "
                f"it depends on: remove the line, or say in a comment on it why it is listed"
            )

    if problems:
        for problem in problems:
            print("check-debian-packages: " + problem, file=sys.stderr)
        return 1
    print(
        f"check-debian-packages: the {len(listed)} listed packages reach all {len(used)} "
        f"packages whose files the build read, and each is needed"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
