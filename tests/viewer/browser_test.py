#!/usr/bin/env python3
"""Renders a `wbp view` page of a real plan in headless Chromium (../shared/docs/STACK.md) and
checks what a person would see: the robot is drawn (its screen box differs from the same page
with the robot hidden), scrubbing time (#t= the middle of the plan) changes the picture, and the page logs no script
error. Never skips: a missing chromium or libjs-three is a failure (scripts/setup.sh installs
both).

usage: browser_test.py WBP SOURCE_DIR WORK_DIR [--plan PLAN.json]
Without --plan it plans examples/plans/quadruped_running_trot.yaml first (about 2 s)."""
import argparse
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import time
import zlib


def read_png(path):
    """(width, height, rows of (r, g, b) tuples) of an 8-bit RGB or RGBA non-interlaced PNG."""
    data = open(path, 'rb').read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n', path + ': not a PNG'
    pos, idat, width = 8, b'', None
    while pos < len(data):
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b'IHDR':
            width, height, depth, color, _, _, interlace = struct.unpack('>IIBBBBB', body)
            assert depth == 8 and color in (2, 6) and interlace == 0, (path, depth, color)
            channels = 3 if color == 2 else 4
        elif kind == b'IDAT':
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        base = y * (stride + 1)
        f, line = raw[base], bytearray(raw[base + 1:base + 1 + stride])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, rows


def differing(rows_a, rows_b, box, threshold=24):
    """Fraction of pixels in box (x0, y0, x1, y1) whose colours differ by more than threshold."""
    x0, y0, x1, y1 = box
    count = total = 0
    for y in range(y0, y1):
        for x in range(x0, x1):
            total += 1
            a, b = rows_a[y][x], rows_b[y][x]
            if max(abs(a[0] - b[0]), abs(a[1] - b[1]), abs(a[2] - b[2])) > threshold:
                count += 1
    return count / max(total, 1)


def chromium_binary():
    for name in ('chromium', 'chromium-browser', 'google-chrome'):
        path = shutil.which(name)
        if path:
            return path
    sys.exit('FAIL: no chromium on PATH (Debian package chromium; scripts/setup.sh installs it)')


def shoot(page, fragment, png, size=(1280, 800)):
    """Screenshot of page#fragment; returns (seconds, log text)."""
    command = [chromium_binary(), '--headless=new', '--no-sandbox', '--use-gl=angle',
               '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
               '--window-size=%d,%d' % size, '--virtual-time-budget=5000',
               '--screenshot=' + png, '--enable-logging=stderr', '--v=0',
               '--hide-scrollbars', 'file://' + os.path.abspath(page) + '#' + fragment]
    start = time.time()
    run = subprocess.run(command, capture_output=True, text=True, timeout=180)
    seconds = time.time() - start
    log = run.stdout + run.stderr
    if run.returncode != 0 or not os.path.exists(png):
        sys.exit('FAIL: chromium exited %d for #%s:\n%s' % (run.returncode, fragment, log[-3000:]))
    return seconds, log


def console_errors(log):
    bad = []
    for line in log.splitlines():
        if 'Uncaught' in line or ('CONSOLE' in line and ('Error' in line or 'error' in line)):
            bad.append(line)
        if 'THREE.WebGLRenderer' in line and 'Error' in line:
            bad.append(line)
    return bad


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('wbp')
    parser.add_argument('source_dir')
    parser.add_argument('work_dir')
    parser.add_argument('--plan')
    args = parser.parse_args()
    os.makedirs(args.work_dir, exist_ok=True)
    plan = args.plan
    if plan is None:
        plan = os.path.join(args.work_dir, 'running_trot.plan.json')
        spec = os.path.join(args.source_dir, 'examples/plans/quadruped_running_trot.yaml')
        run = subprocess.run([args.wbp, 'plan', spec, '-o', plan], capture_output=True, text=True)
        # Exit 2 still writes the plan (marked unsolved, e.g. at the time limit on a loaded
        # machine): the page shows it as such, which is all this test needs.
        if run.returncode not in (0, 2) or not os.path.exists(plan):
            sys.exit('FAIL: wbp plan exited %d:\n%s%s' % (run.returncode, run.stdout, run.stderr))
    page = os.path.join(args.work_dir, 'view.html')
    run = subprocess.run([args.wbp, 'view', plan, '-o', page], capture_output=True, text=True)
    print(run.stdout.strip())
    if run.returncode != 0:
        sys.exit('FAIL: wbp view exited %d:\n%s' % (run.returncode, run.stderr))
    print('page size: %.2f MB' % (os.path.getsize(page) / 1e6))

    knots = json.load(open(plan))['knots']
    middle = '%.4f' % (0.5 * (knots[0]['t'] + knots[-1]['t']))
    shots = {}
    for name, fragment in (('robot', 't=0'), ('empty', 't=0&hide=robot'), ('later', 't=' + middle),
                           ('cones', 't=%s&cones=1' % middle)):
        png = os.path.join(args.work_dir, 'view_%s.png' % name)
        if os.path.exists(png):
            os.remove(png)
        seconds, log = shoot(page, fragment, png)
        errors = console_errors(log)
        if errors:
            sys.exit('FAIL: script errors for #%s:\n%s' % (fragment, '\n'.join(errors)))
        if 'WBP_READY' not in log:
            sys.exit('FAIL: the page script did not finish for #%s (no WBP_READY):\n%s' %
                     (fragment, log[-3000:]))
        match = re.search(r'WBP_ROBOT_BOX (-?\d+) (-?\d+) (-?\d+) (-?\d+)', log)
        if not match:
            sys.exit('FAIL: no WBP_ROBOT_BOX line for #%s' % fragment)
        shots[name] = (read_png(png), [int(v) for v in match.groups()])
        print('#%-16s %.1f s in chromium, robot box %s' % (fragment, seconds, shots[name][1]))

    (width, height, robot), box = shots['robot']
    x0, y0, x1, y1 = max(0, box[0]), max(0, box[1]), min(width, box[2]), min(height, box[3])
    if x1 - x0 < 20 or y1 - y0 < 20:
        sys.exit('FAIL: the robot box %s is (almost) off screen' % box)
    drawn = differing(robot, shots['empty'][0][2], (x0, y0, x1, y1))
    print('robot vs empty scene: %.1f%% of the robot box differs' % (100 * drawn))
    if drawn < 0.10:
        sys.exit('FAIL: the robot is not drawn (only %.1f%% of its box differs)' % (100 * drawn))
    # Away from the robot (the top-left corner under the info box excepted) the two agree.
    later = shots['later'][0][2]
    moved = differing(robot, later, (0, 0, width * 62 // 100, height - 40))
    print('t=0 vs t=%s: %.2f%% of the 3D view differs' % (middle, 100 * moved))
    if moved < 0.002:
        sys.exit('FAIL: scrubbing to t=%s does not change the picture' % middle)
    cones = differing(later, shots['cones'][0][2], (0, 0, width * 62 // 100, height - 40))
    print('cones on vs off at t=%s: %.2f%% differs' % (middle, 100 * cones))
    if cones < 0.0005:
        sys.exit('FAIL: friction cones are not drawn')
    print('PASS')


if __name__ == '__main__':
    main()
