#!/usr/bin/env python3
"""The sensitivity study of docs/RESULTS.md "Sensitivity": one factor at a time, on fixed gaits (`snakebot
eval` only), which of our numbers moves and by how much when a choice the seed does not pin down is made
otherwise. Prints Markdown tables; every row names the `--set` that gives it.

    python3 bench/sensitivity.py [--seeds S] [--binary build/snakebot] [GENOME.xml ...]

GENOME defaults to the shipped evolved sidewinder and the shipped serpenoid; pass a campaign's best gaits
(results/full/sidewinding/runs/run_*/best.xml) to measure those. S world seeds per obstacle world
(default 3). Factors:
  segment_mass 0.3 / 0.5 / 1.0    the gaits on flat ground, and the whip check of docs/MODEL.md at each mass
  servo                           gain 20 (ours) / 5 / the literal Fig. 2 velocity = difference of angles
  damage.mode limp / frozen       velocity kept with 1, 2, 4, 8 dead joints (no adaptation)
  adaptation                      the start of `experiment adaptation`: the gaits damaged (1, 2, 4, 8), the
                                  fittest valid one against the fittest healthy gait (its recovery at
                                  generation 0 before the random genomes), with our launch rule, without,
                                  and with validity.launch_damage=controller
  world.box_mass, box_size        velocity kept in boxes and burial
  world.rugged_obstacles          static / dynamic, velocity kept in rugged
  world.pen_margin_diameters      1 / 2 / 4, velocity kept in pen
  the central segment's loop      seed Fig. 4a: up / along of its loop around the centre of mass
  head                            the highest head of a family of standstill postures (genomes/head.xml's),
                                  at segment_mass 0.3 / 0.5 / 1.0 and max_force 12 / 24 / 48
  tunnel                          tunnel_length_bodies 0.5 / 1 / 2: does a fixed gait leave, the
                                  velocity leaving would take, and after / inside for those that leave
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def whip_xml(c, scale, vertical):
    """docs/MODEL.md's whip family: segment_ID * (scale * time - c) on one actuator, 0 on the other."""
    whip = (f'<mul><segment_ID/><sub><mul><const value="{scale}"/><time/></mul>'
            f'<const value="{c}"/></sub></mul>')
    zero = '<const value="0"/>'
    h, v = (zero, whip) if vertical else (whip, zero)
    return f'<?xml version="1.0" encoding="UTF-8"?>\n<genome><GenH>{h}</GenH><GenV>{v}</GenV></genome>\n'


def posture_xml(k, n):
    """genomes/head.xml's family: GenH = 0 - k (segment_ID / 13)^n (n a power of two), GenV = 0. The
    front joints bend to their stops, steeply towards the head; the rear of the body lies flat."""
    power = '<mul><segment_ID/><const value="0.076923076923076927"/></mul>'
    for _ in range(n.bit_length() - 1):
        power = f'<mul>{power}{power}</mul>'
    gain = f'<const value="{min(k, 2)}"/>'  # the grammar's constants lie in [-2, 2]: larger K as a product
    while k > 2:
        gain, k = f'<mul>{gain}<const value="2"/></mul>', k / 2
    h = f'<sub><const value="0"/><mul>{gain}{power}</mul></sub>'
    return f'<?xml version="1.0" encoding="UTF-8"?>\n<genome><GenH>{h}</GenH><GenV><const value="0"/></GenV></genome>\n'


class Snakebot:
    def __init__(self, binary, jobs):
        self.binary = binary
        self.pool = ThreadPoolExecutor(max_workers=jobs)

    def eval(self, genome, sets=(), world=None, loop=False):
        cmd = [self.binary, 'eval', genome, '--json'] + (['--loop'] if loop else [])
        if world:
            cmd += ['--world', world]
        for s in sets:
            cmd += ['--set', s]
        out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        if out.returncode != 0:
            sys.exit(f'sensitivity: {" ".join(cmd)}: {out.stderr.strip()}')
        return json.loads(out.stdout)

    def many(self, calls):
        """calls: list of (genome, sets, world, loop); results in order, run in parallel processes."""
        return list(self.pool.map(lambda c: self.eval(*c), calls))


def velocity(r):
    return r['velocity'] if r['valid'] else 0.0


def kept_cell(r, healthy):
    """Velocity kept, the seed's measure (raw: the seed has no validity rule), with our flags beside it."""
    cell = pct(r['velocity'], healthy['velocity'])
    return cell if r['valid'] else f"{cell} ({'INVALID ' + ', '.join(r['flags'])})"


def pct(a, b):
    return f'{100 * a / b:.1f}' if b > 0 else 'n/a'


def table(header, rows):
    print('| ' + ' | '.join(header) + ' |')
    print('|' + '---|' * len(header))
    for r in rows:
        print('| ' + ' | '.join(str(x) for x in r) + ' |')
    print()


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('genomes', nargs='*', default=['genomes/evolved_sidewinding.xml', 'genomes/sidewinding.xml'])
    p.add_argument('--seeds', type=int, default=3)
    p.add_argument('--binary', default=os.path.join(ROOT, 'build', 'snakebot'))
    p.add_argument('--jobs', type=int, default=os.cpu_count() or 2)
    p.add_argument('--only', nargs='*',
                   default=['mass', 'servo', 'damage', 'adaptation', 'obstacles', 'head', 'tunnel'],
                   help='sections to run: mass servo damage adaptation obstacles head tunnel')
    a = p.parse_args()
    sys.stdout.reconfigure(line_buffering=True)  # tables appear as they are measured
    sb = Snakebot(a.binary, a.jobs)
    names = [os.path.relpath(os.path.abspath(g), ROOT) for g in a.genomes]
    flat = dict(zip(names, sb.many([(g, (), None, True) for g in a.genomes])))

    print('## The gaits at the defaults\n')
    table(['gait', 'fitness', 'velocity', 'heading_deg', "central segment's loop up / along (Fig. 4a)"],
          [[n, f"{r['fitness']:.2f}", f"{r['velocity']:.3f}", f"{r['heading_deg']:.1f}",
            f"{r['cs_loop']['ratio']:.3f} ({r['cs_loop']['up_diameters']:.2f} d / {r['cs_loop']['along_diameters']:.2f} d)"]
           for n, r in flat.items()])

    if 'mass' in a.only:
        mass_section(sb, a, names)
    if 'servo' in a.only:
        servo_section(sb, a, names)
    if 'damage' in a.only:
        damage_section(sb, a, names, flat)
    if 'adaptation' in a.only:
        adaptation_section(sb, a, names, flat)
    if 'obstacles' in a.only:
        obstacles_section(sb, a, names, flat)
    if 'head' in a.only:
        head_section(sb)
    if 'tunnel' in a.only:
        tunnel_section(sb, a, names)


def mass_section(sb, a, names):
    print('## body.segment_mass (the seed gives none; ours 1.0)\n')
    with tempfile.TemporaryDirectory() as tmp:
        whips = []
        for vertical in (False, True):
            for scale in (1.0, 0.2, 0.05):
                for k in range(9):
                    path = os.path.join(tmp, f'whip_{int(vertical)}_{scale}_{k}.xml')
                    with open(path, 'w') as f:
                        f.write(whip_xml(0.25 * k, scale, vertical))
                    whips.append(path)
        rows = []
        for m in (0.3, 0.5, 1.0):
            sets = (f'body.segment_mass={m}',)
            gaits = sb.many([(g, sets, None, False) for g in a.genomes])
            w = sb.many([(g, sets + ('fitness.confirm_finer=0',), None, False) for g in whips])
            launched = sum(1 for r in w if not r['valid'])
            best_valid = max((r['fitness'] for r in w if r['valid']), default=0)
            rise = max(r['max_com_rise'] for r in w)
            rows.append([f'`--set body.segment_mass={m}`'] +
                        [f"{r['fitness']:.2f} / {velocity(r):.3f}" + ('' if r['valid'] else ' INVALID') for r in gaits] +
                        [f'{launched}/{len(w)}', f'{best_valid:.2f}', f'{rise:.2f}'])
    table(['setting'] + [f'{n}: fitness / velocity' for n in names] +
          ['whips flagged', 'best valid whip', 'highest CoM rise of a whip'], rows)



def servo_section(sb, a, names):
    print('## The servo (Fig. 2: velocity = the difference of the angles; ours gain 20, cap 10 rad/s)\n')
    servos = [('`actuator.gain=20` (ours)', ()), ('`--set actuator.gain=5`', ('actuator.gain=5',)),
              ('`--set actuator.gain=1 --set actuator.max_speed=1000` (Fig. 2 literally, our sign)',
               ('actuator.gain=1', 'actuator.max_speed=1000'))]
    rows = []
    for label, sets in servos:
        rs = sb.many([(g, sets, None, False) for g in a.genomes])
        rows.append([label] + [f"{r['fitness']:.2f} / {velocity(r):.3f}" + ('' if r['valid'] else ' INVALID') for r in rs])
    table(['setting'] + [f'{n}: fitness / velocity' for n in names], rows)



def damage_section(sb, a, names, flat):
    print('## damage.mode (the seed: "complete loss of functionality"; ours limp), before any adaptation\n')
    rows = []
    # The third variant: our launch rule (no support for 0.05 s) off -- damaged bodies hop briefly.
    for mode, extra in (('limp', ()), ('frozen', ()), ('limp', ('validity.max_airborne_s=100',))):
        for k in (1, 2, 4, 8):
            sets = (f'damage.spec=k:{k}', f'damage.mode={mode}') + extra
            rs = sb.many([(g, sets, None, False) for g in a.genomes])
            label = f'`--set damage.mode={mode} --damage k:{k}' + ''.join(f' --set {e}' for e in extra) + '`'
            rows.append([label] + [kept_cell(r, flat[n]) for n, r in zip(names, rs)])
    table(['setting'] + [f'{n}: velocity kept %' for n in names], rows)


def fittest(results):
    """(name, result) of the fittest valid result of {name: result}, or None when none is valid."""
    valid = [(n, r) for n, r in results.items() if r['valid']]
    return max(valid, key=lambda nr: nr[1]['fitness']) if valid else None


def damaged_start(healthy, damaged):
    """The recovery `experiment adaptation` starts from, before its random genomes: the fittest valid damaged
    gait against the fittest healthy one, by fitness (ours) and by whole-trial velocity (the seed's), in %,
    and how many damaged gaits are invalid. healthy, damaged: {name: eval --json result}."""
    best_healthy, best_damaged = fittest(healthy), fittest(damaged)
    invalid = sum(not r['valid'] for r in damaged.values())
    if best_healthy is None:
        return None, 'n/a', 'n/a', invalid
    if best_damaged is None:
        return None, '0.0', '0.0', invalid
    _, h = best_healthy
    name, d = best_damaged
    return name, pct(d['fitness'], h['fitness']), pct(d['velocity'], h['velocity']), invalid


def adaptation_section(sb, a, names, flat):
    print('## The start of adaptation: the gaits damaged, the fittest valid one against the fittest healthy\n')
    rows = []
    # Our launch rule (no support for 0.05 s) against none: damaged bodies hop briefly; and the rule that
    # forgives the hops the limp joints cause (a launch only if the body flies with them frozen too).
    for extra in ((), ('validity.max_airborne_s=100',), ('validity.launch_damage=controller',)):
        for k in (1, 2, 4, 8):
            sets = (f'damage.spec=k:{k}',) + extra
            damaged = dict(zip(names, sb.many([(g, sets, None, False) for g in a.genomes])))
            name, fitness, speed, invalid = damaged_start(flat, damaged)
            label = f'`--damage k:{k}' + ''.join(f' --set {e}' for e in extra) + '`'
            rows.append([label, f'{invalid}/{len(names)}', name or 'none valid', fitness, speed])
    table(['setting', 'damaged gaits invalid', 'fittest valid damaged gait', 'fitness recovery %',
           'velocity recovery % (the seed\'s measure)'], rows)


def obstacles_section(sb, a, names, flat):
    def kept(world, sets):
        calls = [(g, sets + (f'world.seed={s}',), world, False) for g in a.genomes for s in range(1, a.seeds + 1)]
        rs = sb.many(calls)
        out = []
        for i, n in enumerate(names):
            v = sum(velocity(r) for r in rs[i * a.seeds:(i + 1) * a.seeds]) / a.seeds
            out.append(pct(v, velocity(flat[n])))
        return out

    print(f'## Obstacles: velocity kept % (whole-trial velocity of the centre of mass, mean of {a.seeds} worlds)\n')
    rows = []
    for world in ('boxes', 'burial'):
        for label, sets in [('defaults (box_mass 0.25, box_size 1 d)', ()),
                            ('`--set world.box_mass=1`', ('world.box_mass=1',)),
                            ('`--set world.box_mass=4`', ('world.box_mass=4',)),
                            ('`--set world.box_size_diameters=0.5`', ('world.box_size_diameters=0.5',)),
                            ('`--set world.box_size_diameters=2`', ('world.box_size_diameters=2',))]:
            rows.append([world, label] + kept(world, sets))
    for label, sets in [('static (ours)', ()), ('`--set world.rugged_obstacles=dynamic`', ('world.rugged_obstacles=dynamic',))]:
        rows.append(['rugged', label] + kept('rugged', sets))
    for margin in (1, 2, 4):
        rows.append(['pen', f'`--set world.pen_margin_diameters={margin}`' + (' (ours)' if margin == 2 else '')] +
                    kept('pen', (f'world.pen_margin_diameters={margin}',)))
    table(['world', 'setting'] + names, rows)


def head_section(sb):
    """The seed's head is about 3 diameters up (Fig. 7, Sec. 3.1); ours 2.1-2.25. How high can this body hold
    it at all? The best of a family of postures, with the torque bound against the weight it lifts."""
    family = [(k, n) for k in (1, 2, 4, 8) for n in (1, 2, 4, 8, 16)]
    print('## Head elevation: the highest standstill posture of the family GenH = -K (segment_ID/13)^n, GenV = 0\n')
    print(f'K in 1, 2, 4, 8; n in 1, 2, 4, 8, 16 ({len(family)} postures, `--task head`, the default scoring: '
          'mean over the final 20 % of the trial, the lower of the first and the confirming trial; '
          'genomes/head.xml is K = 4, n = 8).\n')
    settings = [('defaults (segment_mass 1.0, max_force 12)', ())]
    settings += [(f'`--set body.segment_mass={m}`', (f'body.segment_mass={m}',)) for m in (0.5, 0.3)]
    settings += [(f'`--set actuator.max_force={f}`', (f'actuator.max_force={f}',)) for f in (24, 48)]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        paths = []
        for k, n in family:
            paths.append(os.path.join(tmp, f'posture_{k}_{n}.xml'))
            with open(paths[-1], 'w') as f:
                f.write(posture_xml(k, n))
        for label, sets in settings:
            rs = sb.many([(g, sets + ('fitness.task=head',), None, False) for g in paths])
            ok = [(r['extra']['head_elevation_diameters'], kn, r) for r, kn in zip(rs, family) if r['valid']]
            if not ok:
                rows.append([label, 'none valid', '', '', f'0/{len(family)}'])
                continue
            d, (k, n), r = max(ok, key=lambda x: x[0])
            rows.append([label, f'{d:.2f}', f"{r['extra']['head_elevation_pct_length']:.1f}", f'K = {k}, n = {n}',
                         f'{len(ok)}/{len(family)}'])
    table(['setting', 'highest head (diameters)', '% of length', 'posture', 'valid postures'], rows)


def tunnel_cell(r):
    """Velocity inside; for a gait that left through the end (the task gives it a velocity after), that
    velocity and after / inside, the seed's Fig. 6c drop."""
    e = r['extra']
    cell = f"{e.get('tunnel_inside_velocity', 0.0):.3f}"
    if 'tunnel_after_velocity' in e:
        after = e['tunnel_after_velocity']
        ratio = f"{after / e['tunnel_inside_velocity']:.2f}" if e.get('tunnel_inside_velocity', 0) > 0 else 'n/a'
        cell += f", left at {e['tunnel_exit_s']:.2f} s, after {after:.3f} (after / inside {ratio})"
    elif e.get('tunnel_over_wall', 0) > 0:
        cell += ' (over a wall)'
    return cell + ('' if r['valid'] else ' INVALID')


def tunnel_section(sb, a, names):
    """The tunnel is centred on the body's start (docs/WORLDS.md), so the centre of mass leaves it after half
    its length. A fixed gait at each length: does it leave, and what leaving would take."""
    g_forward = os.path.join(ROOT, 'genomes', 'forward.xml')
    gaits = [g_forward] + list(a.genomes)
    labels = ['genomes/forward.xml'] + names
    print('## Tunnel exit: world.tunnel_length_bodies (the seed gives none; ours 2), fixed gaits, `--task tunnel`\n')
    # Table 2's body (15 spheres of diameter 0.4: 6 units long) and Table 1's trial (180 steps of 50 ms: 9 s).
    body_length, trial_s = 15 * 0.4, 180 * 0.05
    rows = []
    for length in (0.5, 1, 2):
        sets = (f'world.tunnel_length_bodies={length}', 'fitness.task=tunnel')
        rs = sb.many([(g, sets, 'tunnel', False) for g in gaits])
        cells = [tunnel_cell(r) for r in rs]
        need = length * body_length / 2 / trial_s
        rows.append([f'`--set world.tunnel_length_bodies={length}`' + (' (ours)' if length == 2 else ''),
                     f'{need:.3f}'] + cells)
    table(['setting', 'velocity to leave within the trial'] + [f'{n}: velocity inside (units/s)' for n in labels], rows)


if __name__ == '__main__':
    main()
