#!/usr/bin/env python3
"""Writes the benchmark-layout maps and scenarios under scenarios/ (deterministic: seeded).

  scripts/make_maps.py [--out scenarios]

- maps/random-64-64-20.map: 64x64, each cell an obstacle with probability 0.2 (seed 20), the
  MovingAI "random-64-64-20" recipe; cells not connected to the largest free region are blocked
  so that every free cell is reachable.
- maps/warehouse-161x63.map: a Kiva-style warehouse of the size of MovingAI's
  warehouse-10-20-10-2-1 (161 x 63), written from its description (rows of 10-cell shelves two
  cells deep, 3-cell aisles between shelf columns, 2-cell aisles between shelf rows, open
  margins left and right for the robots' stations). Not a copy of the MovingAI file.
- maps/office-map-server.{pgm,yaml}: a small map_server map (40 x 24 pixels, 0.25 m/pixel).
- random_64x64_30_robots.yaml, warehouse_50_robots.yaml, office_map_server.yaml: scenarios
  on those maps with uncertain cells in corridors and a task generator.
"""
import argparse
import os
import random
from collections import deque


def largest_component(grid):
    h, w = len(grid), len(grid[0])
    seen = [[False] * w for _ in range(h)]
    best = []
    for y in range(h):
        for x in range(w):
            if grid[y][x] != '.' or seen[y][x]:
                continue
            comp, q = [], deque([(x, y)])
            seen[y][x] = True
            while q:
                cx, cy = q.popleft()
                comp.append((cx, cy))
                for nx, ny in ((cx + 1, cy), (cx - 1, cy), (cx, cy + 1), (cx, cy - 1)):
                    if 0 <= nx < w and 0 <= ny < h and grid[ny][nx] == '.' and not seen[ny][nx]:
                        seen[ny][nx] = True
                        q.append((nx, ny))
            if len(comp) > len(best):
                best = comp
    keep = set(best)
    return [[('.' if (x, y) in keep else '@') for x in range(w)] for y in range(h)]


def random_map(n=64, density=0.2, seed=20):
    rng = random.Random(seed)
    grid = [['@' if rng.random() < density else '.' for _ in range(n)] for _ in range(n)]
    return largest_component(grid)


def warehouse_map(w=161, h=63):
    grid = [['.'] * w for _ in range(h)]
    shelf_len, shelf_depth, col_aisle, row_aisle, cols = 10, 2, 3, 2, 10
    span = cols * shelf_len + (cols - 1) * col_aisle
    x0 = (w - span) // 2
    rows = (h - 4 + row_aisle) // (shelf_depth + row_aisle)
    y0 = (h - (rows * shelf_depth + (rows - 1) * row_aisle)) // 2
    for r in range(rows):
        for c in range(cols):
            for dy in range(shelf_depth):
                for dx in range(shelf_len):
                    grid[y0 + r * (shelf_depth + row_aisle) + dy][x0 + c * (shelf_len + col_aisle) + dx] = '@'
    return grid


def write_movingai(path, grid):
    # grid[y] with y = 0 the TOP row in the file
    with open(path, 'w') as f:
        f.write('type octile\nheight %d\nwidth %d\nmap\n' % (len(grid), len(grid[0])))
        for row in grid:
            f.write(''.join(row) + '\n')


def free_cells(grid):
    """Free cells in dtpp coordinates (y from the bottom)."""
    h = len(grid)
    return [(x, h - 1 - r) for r, row in enumerate(grid) for x, c in enumerate(row) if c == '.']


def scenario_text(name, description, map_file, fmt, cell_size, uncertain, starts, generator):
    lines = ['name: %s' % name, 'description: >']
    lines += ['  ' + description]
    lines.append('cell_size: %g' % cell_size)
    lines.append('map: {file: %s, format: %s}' % (map_file, fmt))
    lines.append('uncertain:')
    for (x, y), prior, truth in uncertain:
        lines.append('  - {cell: [%d, %d], prior: %g, truth: %s}' % (x, y, prior, truth))
    lines.append('agents:')
    for i, (x, y) in enumerate(starts):
        lines.append('  - {id: %d, start: [%d, %d]}' % (i + 1, x, y))
    lines.append('task_generator: %s' % generator)
    return '\n'.join(lines) + '\n'


def corridor_cells(grid, rng, count, beside_obstacle=False):
    """Free cells with free cells on two opposite sides only (aisle cells), seeded; with
    beside_obstacle, any free cell next to an obstacle (the shelf faces of a warehouse)."""
    h, w = len(grid), len(grid[0])
    out = []
    for (x, y) in free_cells(grid):
        r = h - 1 - y
        def free(xx, rr):
            return 0 <= xx < w and 0 <= rr < h and grid[rr][xx] == '.'
        horiz = free(x - 1, r) and free(x + 1, r) and not free(x, r - 1) and not free(x, r + 1)
        vert = free(x, r - 1) and free(x, r + 1) and not free(x - 1, r) and not free(x + 1, r)
        beside = not (free(x - 1, r) and free(x + 1, r) and free(x, r - 1) and free(x, r + 1))
        if horiz or vert or (beside_obstacle and beside and 17 <= x < w - 17):
            out.append((x, y))
    rng.shuffle(out)
    return sorted(out[:count])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--out', default=os.path.join(os.path.dirname(__file__), '..', 'scenarios'))
    out = ap.parse_args().out
    os.makedirs(os.path.join(out, 'maps'), exist_ok=True)
    rng = random.Random(7)

    rnd = random_map()
    write_movingai(os.path.join(out, 'maps', 'random-64-64-20.map'), rnd)
    cells = free_cells(rnd)
    unc = corridor_cells(rnd, rng, 4)
    starts = rng.sample([c for c in cells if c not in unc], 30)
    with open(os.path.join(out, 'random_64x64_30_robots.yaml'), 'w') as f:
        f.write(scenario_text(
            'random_64x64_30_robots',
            '30 robots on a 64x64 random map (20% obstacles, seed 20, scripts/make_maps.py), 4 '
            'uncertain corridor cells, 10 live tasks with horizons 32..64.',
            'maps/random-64-64-20.map', 'movingai', 1.0,
            [(c, 0.5, 'blocked' if i % 2 else 'free') for i, c in enumerate(unc)], starts,
            '{tasks_alive: 10, horizon: [32, 64], reward: [0, 10, 18], seed: 3}'))

    wh = warehouse_map()
    write_movingai(os.path.join(out, 'maps', 'warehouse-161x63.map'), wh)
    cells = free_cells(wh)
    unc = corridor_cells(wh, rng, 4, beside_obstacle=True)
    left = [c for c in cells if c[0] < 14 and c not in unc]
    right = [c for c in cells if c[0] > 146 and c not in unc]
    starts = rng.sample(left, 25) + rng.sample(right, 25)
    with open(os.path.join(out, 'warehouse_50_robots.yaml'), 'w') as f:
        f.write(scenario_text(
            'warehouse_50_robots',
            '50 robots in a 161x63 Kiva-style warehouse (the size of MovingAI warehouse-10-20-10-2-1, '
            'layout from scripts/make_maps.py), 4 uncertain aisle cells, 20 live tasks.',
            'maps/warehouse-161x63.map', 'movingai', 1.0,
            [(c, 0.5, 'blocked' if i % 2 else 'free') for i, c in enumerate(unc)], starts,
            '{tasks_alive: 20, horizon: [40, 80], reward: [0, 10, 18], seed: 5}'))

    # map_server: 40 x 24 pixels at 0.25 m; planning cells of 0.5 m (2 x 2 pixels) -> 20 x 12.
    pw, ph = 40, 24
    pix = [[254] * pw for _ in range(ph)]
    for r in range(ph):
        for c in range(pw):
            if r in (0, ph - 1) or c in (0, pw - 1) or (c in (20, 21) and not 10 <= r <= 11):
                pix[r][c] = 0
    with open(os.path.join(out, 'maps', 'office-map-server.pgm'), 'wb') as f:
        f.write(b'P5\n# dtpp scripts/make_maps.py\n%d %d\n255\n' % (pw, ph))
        f.write(bytes(v for row in pix for v in row))
    with open(os.path.join(out, 'maps', 'office-map-server.yaml'), 'w') as f:
        f.write('image: office-map-server.pgm\nresolution: 0.25\norigin: [-5.0, -3.0, 0.0]\n'
                'occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n')
    with open(os.path.join(out, 'office_map_server.yaml'), 'w') as f:
        f.write(scenario_text(
            'office_map_server',
            'Two rooms joined by a door (uncertain) on a map_server map, downsampled to 0.5 m cells.',
            'maps/office-map-server.yaml', 'map_server', 0.5,
            [((10, 6), 0.3, 'free')], [(2, 2), (3, 8), (16, 3)],
            '{tasks_alive: 2, horizon: [16, 24], reward: [0, 10, 18], seed: 1}'))


if __name__ == '__main__':
    main()
