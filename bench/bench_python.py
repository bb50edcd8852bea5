#!/usr/bin/env python3
"""The Python package's hot paths (issue 17, point 6), printed as throughput:

  attributes: 10,000 reads of an animated attribute, each at another real frame (goal: 50 ms)
  slice:      the cross-section of a 1,053,696-tetrahedron hypersphere (generate hypersphere
              segments=28, the mesh of fourveo-bench's slice/sphere1M) from Python, the arrays
              included, against the same slice in C++ (goal: at most 1.2 × the C++ time)

    PYTHONPATH=build/default/python bench/bench_python.py [--bench build/default/bin/fourveo-bench]

With --bench, the C++ figure comes from running fourveo-bench's slice/sphere1M (normals, all
threads) in the same go. Best of several runs each, as Google Benchmark reports minima.
"""
import argparse
import json
import subprocess
import time

import fourveo


def best_of(runs, function):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def attribute_reads():
    scene = fourveo.new_scene()
    box = scene.create_shape("hypercube", name="box")
    for frame, value in ((1, 0.0), (40, 3.0), (80, -1.0), (120, 2.0)):
        box.set_key("tx", frame=frame, value=value)
    frames = [1.0 + 119.0 * i / 9999 for i in range(10000)]
    get = box.get

    def read_all():
        for frame in frames:
            get("tx", frame)

    seconds = best_of(5, read_all)
    print(f"attributes: 10000 reads in {seconds * 1e3:.1f} ms "
          f"({10000 / seconds / 1e3:.0f} k reads/s; goal 50 ms)")


def cxx_slice_ms(bench):
    run = subprocess.run(
        [bench, "--benchmark_filter=^slice/sphere1M/threads:all/normals\\+texcoords/real_time$",
         "--benchmark_repetitions=5", "--benchmark_format=json"],
        capture_output=True, text=True, check=True)
    runs = [b for b in json.loads(run.stdout)["benchmarks"] if b.get("run_type") == "iteration"]
    return min(b["real_time"] for b in runs)


def slicing(bench):
    mesh = fourveo.generate("hypersphere", segments=28)
    mesh.slice(0.0)  # the first slice prepares the mesh, as the C++ benchmark does before timing
    result = {}

    def cut():
        geometry = mesh.slice(0.0)
        result["triangles"] = geometry.triangle_count
        result["positions"] = geometry.positions  # the arrays, as a script takes them

    seconds = best_of(5, cut)
    line = (f"slice: {mesh.cell_count} tetrahedra -> {result['triangles']} triangles in "
            f"{seconds * 1e3:.1f} ms from Python")
    if bench:
        cxx = cxx_slice_ms(bench)
        line += f", {cxx:.1f} ms in C++: {seconds * 1e3 / cxx:.2f}x (goal 1.2x)"
    print(line)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", help="fourveo-bench, for the C++ slice time")
    args = parser.parse_args()
    attribute_reads()
    slicing(args.bench)


if __name__ == "__main__":
    main()
