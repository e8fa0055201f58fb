#!/usr/bin/env python3
"""Writes the malformed genome fixtures of bad/ from valid.json, and bad/EXPECTED.tsv: for each
file the text its error message must contain (the field it names). Run from this folder."""
import copy
import json

base = json.load(open('valid.json'))
cases = []


def case(name, expect, mutate=None, text=None):
    if text is None:
        g = copy.deepcopy(base)
        mutate(g)
        text = json.dumps(g, indent=1)
    with open(f'bad/{name}.json', 'w') as f:
        f.write(text if text.endswith('\n') else text + '\n')
    cases.append((name, expect))


flat = json.dumps(base)
case('not_json', 'not valid JSON', text='{"format": "flyer-genome", "version": 1,')
case('empty_object', 'field format', text='{}')
case('top_level_array', '(top level)', text='[1, 2, 3]')
case('wrong_format', 'field format', lambda g: g.update(format='flyer-species'))
case('wrong_version', 'field version', lambda g: g.update(version=2))
case('missing_body', 'field body', lambda g: g.pop('body'))
case('missing_body_length', 'field body.length', lambda g: g['body'].pop('length'))
case('missing_cycle_period', 'field cycle_period', lambda g: g.pop('cycle_period'))
case('nan_value', 'not valid JSON', text=flat.replace('"length": 0.4', '"length": NaN'))
case('infinite_value', 'not valid JSON', text=flat.replace('"length": 0.4', '"length": 1e999'))
case('string_number', 'field wing_root.height', lambda g: g['wing_root'].update(height="0.05"))
case('body_too_long', 'field body.length', lambda g: g['body'].update(length=0.9))
case('radius_ratio_out_of_range', 'field body.radius_ratio',
     lambda g: g['body'].update(radius_ratio=0.35))
case('wing_root_too_high', 'field wing_root.height', lambda g: g['wing_root'].update(height=0.2))
case('psi_out_of_range', 'field segments[0].psi', lambda g: g['segments'][0].update(psi=1.7))
case('segment_too_long', 'field segments[2].length',
     lambda g: g['segments'][2].update(length=0.6))
case('ap_not_binary', 'field segments[1].ap', lambda g: g['segments'][1].update(ap=2))
case('unknown_joint', 'field segments[0].joint', lambda g: g['segments'][0].update(joint='hinge'))
case('too_few_segments', 'field segments', lambda g: g.update(segments=g['segments'][:3]))
case('frequency_out_of_range', 'field cycle_period', lambda g: g.update(cycle_period=0.05))
case('mutation_rate_out_of_range', 'field mutation_rate', lambda g: g.update(mutation_rate=1.5))
case('u_out_of_range', 'field segments[0].dihedral[0].u',
     lambda g: g['segments'][0]['dihedral'][0].update(u=1.2))
case('phase_is_one', 'field segments[0].dihedral[1].phase',
     lambda g: g['segments'][0]['dihedral'][1].update(phase=1.0))
case('points_too_close', 'field segments[0].dihedral',
     lambda g: g['segments'][0]['dihedral'][1].update(phase=0.05))
case('points_too_close_around_cycle', 'field segments[1].sweep',
     lambda g: g['segments'][1].update(sweep=[{"u": 0.1, "phase": 0.95},
                                              {"u": -0.1, "phase": 0.02}]))
case('too_many_points', 'field segments[0].dihedral',
     lambda g: g['segments'][0].update(dihedral=[{"u": 0.1, "phase": p / 10}
                                                 for p in range(0, 10, 2)]))
case('joint_without_controller', 'field segments[1].sweep', lambda g: g['segments'][1].pop('sweep'))
case('controller_without_dof', 'field segments[0].sweep',
     lambda g: g['segments'][0].update(sweep=[{"u": 0.1, "phase": 0.0}]))
case('unknown_species', 'field species', lambda g: g.update(species='dragon'))
case('unknown_field', 'field segmnets', lambda g: g.update(segmnets=[]))
case('null_value', 'field tail.radius', lambda g: g['tail'].update(radius=None))

with open('bad/EXPECTED.tsv', 'w') as f:
    f.write("# file\texpected text in the error (the field it names)\n")
    for n, e in cases:
        f.write(f"{n}.json\t{e}\n")
print(len(cases), "fixtures")
