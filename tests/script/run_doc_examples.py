#!/usr/bin/env python3
"""Runs every ```python block of a Markdown page, each in a fresh interpreter in an empty
folder, and fails naming the block (by its first line in the page) that raised.

    run_doc_examples.py PAGE.md [PYTHON...]

PYTHON: the interpreters to run them in (default: this one). PYTHONPATH comes from the
environment, as a user sets it (docs/python.md, "Loading it").
"""
import os
import subprocess
import sys
import tempfile


def blocks(path):
    """(line, code) of each ```python block."""
    found, code, start = [], None, 0
    with open(path, encoding="utf-8") as page:
        for number, line in enumerate(page, start=1):
            if code is None and line.strip() == "```python":
                code, start = [], number + 1
            elif code is not None and line.strip() == "```":
                found.append((start, "".join(code)))
                code = None
            elif code is not None:
                code.append(line)
    return found


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    page = sys.argv[1]
    pythons = sys.argv[2:] or [sys.executable]
    examples = blocks(page)
    if not examples:
        sys.exit(f"{page}: no python examples")
    # Each example runs in its own empty folder: a relative PYTHONPATH is taken from here.
    env = dict(os.environ)
    if env.get("PYTHONPATH"):
        env["PYTHONPATH"] = os.pathsep.join(
            os.path.abspath(p) for p in env["PYTHONPATH"].split(os.pathsep) if p
        )
    failed = 0
    for python in pythons:
        for line, code in examples:
            with tempfile.TemporaryDirectory() as folder:
                run = subprocess.run([python, "-c", code], cwd=folder, capture_output=True,
                                     text=True, timeout=120, env=env)
            if run.returncode != 0:
                failed += 1
                print(f"{page}:{line}: the example fails under {python}:\n{run.stderr}")
            else:
                print(f"{page}:{line}: ok under {python}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
