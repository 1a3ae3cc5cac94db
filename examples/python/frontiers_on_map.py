#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Frontiers and the next exploration goal on a map_server map.

Reads the bundled Willow Garage map, finds the frontiers between known free
space and the unknown, chooses the one nearest by path for a robot of
radius 0.2 m, and writes a picture: free white, occupied black, unknown
grey, frontier cells and the goal dark.

    python3 frontiers_on_map.py --data tests/data --out /tmp/frontiers [--x 9 --y 30]
"""
import argparse
import pathlib

import numpy as np

import travkit

ex = travkit.exploration


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="tests/data", help="folder holding willow-2010-02-18-0.10.yaml")
    parser.add_argument("--out", default=".", help="folder for the picture")
    parser.add_argument("--x", type=float, default=9.0, help="robot x [m] in the map frame")
    parser.add_argument("--y", type=float, default=30.0, help="robot y [m] in the map frame")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    grid = travkit.mapping.read_map(str(pathlib.Path(args.data) / "willow-2010-02-18-0.10.yaml")).grid
    cells = ex.classify(grid)
    frontiers = ex.FrontierDetector().detect(cells)
    choice = ex.GoalSelector().choose(cells, frontiers, (args.x, args.y), 0.2)
    print(f"{grid.width} x {grid.height} cells: {frontiers.frontier_cells} frontier cells in "
          f"{len(frontiers.regions)} regions")
    print(f"goal: {choice.explanation}")

    # Rows of the grid run along +y; a picture's rows run down, hence the flip.
    classes = cells.cells
    picture = np.full(classes.shape, 205, np.uint16)
    picture[classes == int(ex.CellClass.OPEN)] = 254
    picture[classes == int(ex.CellClass.OCCUPIED)] = 0
    flat = picture.reshape(-1)
    flat[frontiers.cells] = 100
    if choice.goal is not None:
        i, j = choice.goal.cell
        picture[max(j - 3, 0):j + 4, max(i - 3, 0):i + 4] = 30
    path = out / "frontiers.pgm"
    travkit.io.write_pgm(str(path), picture[::-1], maxval=255)
    print(f"picture: {path}")
    if choice.goal is None:
        raise SystemExit("no reachable frontier from the start position")


if __name__ == "__main__":
    main()
