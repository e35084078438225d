#!/usr/bin/env python3
"""The evidence for validity.launch_damage (docs/MODEL.md "Validity", docs/RESULTS.md "Adaptation when a limp
joint's hops are not a launch"): which gaits the launch rule flags on a damaged body, as today ("trial"),
when a limp body's flight counts only if the same controller flies with the damaged joints frozen straight
too (the first half of "controller", shown to say what each half does), and under "controller" (frozen
straight or working).
`snakebot eval` only; prints one Markdown table, every row with the gaits it covers.

    python3 bench/damaged_launch.py [--binary build/snakebot] [--jobs 2]

Gaits (first trial only, fitness.confirm_finer=0, so that one rule is read at a time):
  the campaign's healthy sidewinding bests (results/full/sidewinding/runs/*), each with 1, 2, 4, 8 limp joints
  the bests that evolution found with no launch rule (results/full/seed_literal/runs/*), damaged alike
  bounding vertical travelling waves (GenH = A sin(omega_t time + omega_s segment_ID), A 0.6 .. 1,
    1.2 .. 2 Hz, omega_s 0.4 .. 1.2): those that bound healthy (a launch at the defaults), damaged alike
  whips on a light body (segment_mass 0.034, docs/MODEL.md "Segment mass"): those that fly healthy
"""
import argparse
import glob
import itertools
import json
import math
import os
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DAMAGE = ('k:1', 'k:2', 'k:4', 'k:8')


def wave_xml(amp, hz, omega_s):
    omega_t = 2 * math.pi * hz * 0.05  # rad per 50 ms control step
    h = (f'<mul><const value="{amp}"/><sin><add><mul><const value="{omega_t:.6f}"/><time/></mul>'
         f'<mul><const value="{omega_s}"/><segment_ID/></mul></add></sin></mul>')
    return f'<?xml version="1.0" encoding="UTF-8"?>\n<genome><GenH>{h}</GenH><GenV><const value="0"/></GenV></genome>\n'


def whip_xml(c, scale):
    whip = f'<mul><segment_ID/><sub><mul><const value="{scale}"/><time/></mul><const value="{c}"/></sub></mul>'
    return f'<?xml version="1.0" encoding="UTF-8"?>\n<genome><GenH><const value="0"/></GenH><GenV>{whip}</GenV></genome>\n'


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('--binary', default=os.path.join(ROOT, 'build', 'snakebot'))
    p.add_argument('--jobs', type=int, default=2)
    a = p.parse_args()

    def launched(genome, sets):
        cmd = [a.binary, 'eval', genome, '--json', '--set', 'fitness.confirm_finer=0']
        for s in sets:
            if s != 'frozen only':
                cmd += ['--set', s]
        out = subprocess.run(cmd, capture_output=True, text=True, check=True, cwd=ROOT).stdout
        flags = json.loads(out)['flags']
        if 'frozen only' in sets:  # not a config value: "controller", reading its frozen trial's flag alone
            return any(f.endswith('launch') and 'healthy:' not in f for f in flags)
        return any(f.endswith('launch') for f in flags)

    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(a.jobs) as pool:
        def written(name, xml):
            path = os.path.join(tmp, name + '.xml')
            with open(path, 'w') as f:
                f.write(xml)
            return path

        campaign = sorted(glob.glob(os.path.join(ROOT, 'results/full/sidewinding/runs/run_*/best.xml')))
        literal = sorted(glob.glob(os.path.join(ROOT, 'results/full/seed_literal/runs/run_*/best.xml')))
        waves = [written(f'wave_{amp}_{hz}_{ws}', wave_xml(amp, hz, ws))
                 for amp, hz, ws in itertools.product((0.6, 0.7, 0.8, 0.9, 1.0), (1.2, 1.4, 1.6, 1.8, 2.0),
                                                      (0.4, 0.6, 0.8, 1.0, 1.2))]
        whips = [written(f'whip_{c}_{s}', whip_xml(c, s))
                 for c, s in itertools.product((0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0), (1.0, 0.2, 0.05))]
        light = ('body.segment_mass=0.034',)
        # The bounding waves and flying whips: those the rule flags on the healthy body.
        waves = [g for g, l in zip(waves, pool.map(lambda g: launched(g, ()), waves)) if l]
        whips = [g for g, l in zip(whips, pool.map(lambda g: launched(g, light), whips)) if l]

        rows = []
        for label, genomes, base in (('campaign sidewinding bests (healthy: none launch)', campaign, ()),
                                     ('seed_literal bests (evolved with no launch rule)', literal, ()),
                                     ('vertical waves that bound healthy', waves, ()),
                                     ('whips that fly a light healthy body', whips, light)):
            cells = []
            for rule in ('trial', 'frozen only', 'controller'):
                sets = ('validity.launch_damage=' + ('controller' if rule == 'frozen only' else rule),)
                calls = [(g, base + (f'damage.spec={d}',) + sets + ((rule,) if rule == 'frozen only' else ()))
                         for g in genomes for d in DAMAGE]
                flags = list(pool.map(lambda c: launched(*c), calls))
                per = [sum(flags[i::len(DAMAGE)]) for i in range(len(DAMAGE))]
                cells.append(' / '.join(str(n) for n in per))
            rows.append([label, str(len(genomes))] + cells)
    print('| gaits | n | launches with 1 / 2 / 4 / 8 limp joints, `launch_damage = "trial"` (today) | '
          'judged with the joints frozen only | `launch_damage = "controller"` (frozen or working) |')
    print('|---|---|---|---|---|')
    for r in rows:
        print('| ' + ' | '.join(r) + ' |')


if __name__ == '__main__':
    main()
