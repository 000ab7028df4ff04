#!/usr/bin/python3
# The JSON key paths of every foglab command (SPEC.md: a contract with users' scripts), as
# tests/cli/json_keys_test.cpp checks them: object keys joined by '.', an array's objects under '[]' (the union of
# their keys). Writes tests/cli/json_keys/<case>.txt from a foglab binary:
#   /usr/bin/python3 tests/cli/json_keys/list_keys.py build/foglab
# Run it only when a key is added or removed on purpose; the cases and their gyros are the test's (kCases there).
import json, os, subprocess, sys, tempfile

here = os.path.dirname(os.path.abspath(__file__))
src = os.path.abspath(os.path.join(here, '..', '..', '..'))
binary = sys.argv[1]

def paths(j, prefix, out):
    if isinstance(j, dict):
        for k, v in j.items():
            p = k if not prefix else prefix + '.' + k
            out.add(p)
            paths(v, p, out)
    elif isinstance(j, list):
        for e in j:
            if isinstance(e, (dict, list)):
                paths(e, prefix + '[]', out)

cases = [line.split(' ', 1) for line in open(os.path.join(here, 'cases.txt')).read().splitlines()
         if line and not line.startswith('#')]
with tempfile.TemporaryDirectory() as d:
    paper = open(os.path.join(src, 'examples', 'chen2020.toml')).read()
    for name, k, rate, bits in [('fast.toml', '1e-4', '4000.0', None), ('fast5.toml', '1e-5', '1000.0', None),
                                ('supp.toml', '1e-3', None, '18')]:
        text = paper.replace('\nk = 1.6e-7', '\nk = ' + k, 1)
        if rate: text = text.replace('output_rate_hz = 100.0', 'output_rate_hz = ' + rate, 1)
        if bits: text = text.replace('ramp_bits = 15', 'ramp_bits = ' + bits, 1)
        open(os.path.join(d, name), 'w').write(text)
    for name, args in cases:
        args = args.replace('{src}', src).replace('{dir}', d)
        r = subprocess.run(binary + ' ' + args, shell=True, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f'{name}: exit {r.returncode}: {r.stderr.strip()}')
        keys = set()
        paths(json.loads(r.stdout), '', keys)
        with open(os.path.join(here, name + '.txt'), 'w') as f:
            f.write('\n'.join(sorted(keys)) + '\n')
        print(name, len(keys))
