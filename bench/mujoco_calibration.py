#!/usr/bin/env python3
"""The calibration of the MuJoCo engine (docs/MODEL.md "MuJoCo", issue 15), on physics, not on gaits:
fixed gaits scored with `snakebot eval` in both engines at several step sizes, servos and friction
coefficients. Prints Markdown tables; every row names the `--set` that gives it.

    python3 bench/mujoco_calibration.py [--jobs J] [--binary build/snakebot] [--quick]

Tables:
  step       the reference gaits in ODE at 5/10/20/40 sub-steps and in MuJoCo at 2/1/0.5/0.25 ms steps
             (contacts, stops and servo at a 4 ms time constant throughout), both servos
  friction   the shipped serpenoid at mu = 1 .. 50 in both engines
  bend       the body bent by v = 0.15 per joint for 2 s against mu = 5: total turn, both engines, steps
The fitness is the seed's plain one (whole trial, one trial: fitness.measure_from=0,
fitness.confirm_finer=0), as in docs/MODEL.md "Step size"; the validity rules still apply.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLAIN = ['fitness.measure_from=0', 'fitness.confirm_finer=0']
GAITS = [('shipped serpenoid', 'genomes/sidewinding.xml', 'any'),
         ('evolved sidewinder', 'genomes/evolved_sidewinding.xml', 'any'),
         ('forward', 'genomes/forward.xml', 'forward'),
         ('head posture', 'genomes/head.xml', 'head')]
MUJOCO = ['physics.engine="mujoco"']
# MuJoCo steps (inner steps per 10 ms sub-step); every time constant stays 4 ms, at least two steps of each.
MUJOCO_STEPS = [(5, '2 ms'), (10, '1 ms'), (20, '0.5 ms'), (40, '0.25 ms')]
ODE_SUBSTEPS = [5, 10, 20, 40]
BEND_XML = ('<?xml version="1.0" encoding="UTF-8"?>\n<genome><GenH><const value="0"/></GenH>'
            '<GenV><const value="0.15"/></GenV></genome>\n')


class Snakebot:
    def __init__(self, binary, jobs):
        self.binary = binary
        self.pool = ThreadPoolExecutor(max_workers=jobs)

    def run(self, args):
        out = subprocess.run([self.binary] + args, cwd=ROOT, capture_output=True, text=True)
        if out.returncode != 0:
            sys.exit(f'mujoco_calibration: {" ".join(args)}: {out.stderr.strip()}')
        return out.stdout

    def eval(self, genome, sets, task):
        args = ['eval', genome, '--json', '--task', task]
        for s in sets:
            args += ['--set', s]
        return json.loads(self.run(args))

    def bend(self, sets, out_dir):
        """Total turn of the body in the ground plane at the end of a 2 s bend (sum of the turns between
        consecutive segments), from a recorded trial."""
        args = ['replay', os.path.join(out_dir, 'bend.xml'), '--out', out_dir, '--set', 'trial.steps=40']
        for s in sets:
            args += ['--set', s]
        self.run(args)
        with open(os.path.join(out_dir, 'recording.json')) as f:
            p = json.load(f)['frames'][-1]['position']
        turn = 0.0
        for i in range(len(p) - 2):
            ax, ay = p[i + 1][0] - p[i][0], p[i + 1][1] - p[i][1]
            bx, by = p[i + 2][0] - p[i + 1][0], p[i + 2][1] - p[i + 1][1]
            turn += math.atan2(ax * by - ay * bx, ax * bx + ay * by)
        return turn

    def many(self, fn, calls):
        return list(self.pool.map(lambda c: fn(*c), calls))


def cell(r, task):
    if not r['valid']:
        return 'invalid (' + ','.join(r.get('flags', [])) + ')'
    if task == 'head':
        return f"{r['extra'].get('head_elevation_diameters', 0):.2f} d"
    return f"{r['fitness']:.1f} / {r['heading_deg']:.0f}°"


def mujoco_sets(inner, servo):
    return MUJOCO + [f'mujoco.inner_steps={inner}', f'mujoco.servo="{servo}"']


def step_table(sb, servos):
    columns = [f'ODE {n}' for n in ODE_SUBSTEPS]
    configs = [[f'physics.substeps={n}'] for n in ODE_SUBSTEPS]
    for servo in servos:
        for inner, label in MUJOCO_STEPS:
            columns.append(f'MuJoCo {servo} {label}')
            configs.append(mujoco_sets(inner, servo))
    print('\n### Step size: fitness / heading (head posture: elevation in diameters)\n')
    print('`snakebot eval GENOME --task T --set fitness.measure_from=0 --set fitness.confirm_finer=0` plus the '
          'column\'s sets: ODE N = `physics.substeps=N`; MuJoCo S = `physics.engine="mujoco" '
          'mujoco.servo=S mujoco.inner_steps=5/10/20/40` (2 / 1 / 0.5 / 0.25 ms).\n')
    print('| gait | ' + ' | '.join(columns) + ' |')
    print('|---' * (len(columns) + 1) + '|')
    for name, genome, task in GAITS:
        results = sb.many(sb.eval, [(genome, PLAIN + c, task) for c in configs])
        print(f'| {name} | ' + ' | '.join(cell(r, task) for r in results) + ' |')


def friction_table(sb):
    mus = [1, 2, 3.54, 5, 7.07, 10, 50]
    rows = [('ODE', []), ('MuJoCo (constraint servo, 2 ms)', MUJOCO)]
    print('\n### Friction: the shipped serpenoid at mu = 1 .. 50, fitness / heading\n')
    print('`--set contact.mu=M`; 3.54 and 7.07 are 5/sqrt(2) and 5*sqrt(2): the friction cone inscribed in and '
          'circumscribing ODE\'s friction pyramid at mu = 5.\n')
    print('| engine | ' + ' | '.join(f'mu {m:g}' for m in mus) + ' |')
    print('|---' * (len(mus) + 1) + '|')
    for label, sets in rows:
        results = sb.many(sb.eval, [('genomes/sidewinding.xml', PLAIN + sets + [f'contact.mu={m}'], 'any')
                                    for m in mus])
        print(f'| {label} | ' + ' | '.join(cell(r, 'any') for r in results) + ' |')


def bend_table(sb, tmp):
    with open(os.path.join(tmp, 'bend.xml'), 'w') as f:
        f.write(BEND_XML)
    cases = [(f'ODE {n} sub-steps', [f'physics.substeps={n}']) for n in ODE_SUBSTEPS]
    for servo in ('constraint', 'explicit'):
        cases += [(f'MuJoCo {servo} {label}', mujoco_sets(inner, servo)) for inner, label in MUJOCO_STEPS[:3]]
    calls = []
    for i, (label, sets) in enumerate(cases):
        d = os.path.join(tmp, f'bend{i}')
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, 'bend.xml'), 'w') as f:
            f.write(BEND_XML)
        calls.append((sets, d))
    turns = sb.many(sb.bend, calls)
    print('\n### Bend: total turn (rad) of the body after 2 s of v = 0.15 per joint on flat ground, mu = 5\n')
    print('`snakebot replay BEND.xml --set trial.steps=40` (GenH = 0, GenV = 0.15) plus the row\'s sets; '
          '14 joints x 0.15 = 2.1 rad if friction did not resist.\n')
    print('| engine, step | turn (rad) |\n|---|---|')
    for (label, _), t in zip(cases, turns):
        print(f'| {label} | {t:.3f} |')


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--binary', default=os.path.join(ROOT, 'build', 'snakebot'))
    ap.add_argument('--jobs', type=int, default=os.cpu_count() or 1)
    ap.add_argument('--quick', action='store_true', help='the constraint servo only in the step table')
    a = ap.parse_args()
    sb = Snakebot(a.binary, a.jobs)
    with tempfile.TemporaryDirectory() as tmp:
        bend_table(sb, tmp)
    friction_table(sb)
    step_table(sb, ['constraint'] if a.quick else ['constraint', 'explicit'])


if __name__ == '__main__':
    main()
