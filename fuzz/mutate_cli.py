#!/usr/bin/env python3
# Usage: fuzz/mutate_cli.py NHGEN_BINARY COUNT [SEED]  (black-box, through the CLI)
# Mutation test of the release binary as the reporter ran it: byte
# flips, deleted/duplicated lines, huge and non-finite numbers, deep nesting,
# long names, unicode, wrong types. Counts exit statuses; keeps crashes/hangs.
import glob, os, random, subprocess, sys, collections
B = sys.argv[1]; N = int(sys.argv[2]); seed = int(sys.argv[3]) if len(sys.argv) > 3 else 1
rng = random.Random(seed)
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ex = sorted(glob.glob(os.path.join(root, 'examples', '*.yaml')))
out = os.environ.get('NHGEN_MUTATE_OUT', '/tmp/nhgen_mutate'); os.makedirs(out, exist_ok=True)
subs = ['1e400', '1e1000000', 'nan', 'inf', '-inf', '10^(10^10)', '(' * 5000 + 'x' + ')' * 5000, '-' * 10000 + '1',
        'a' * 30000, 'théta', '[1, 2]', '{a: 1}', '|\n  1\n  2', '99999999999999999999', 'sqrt(-1)', 'log(-1)',
        '0^0', '1/0', 'tan(pi/2)', 'sin(sin(sin(sin(sin(sin(sin(x)))))))', 'x^1000000', '', '~', 'null', '"',
        "'", '&a', '*a', '!!binary AAAA', '1e-400', '2.16666666e99966666667', 'u1*u1', 'exp(exp(exp(x)))']
def mutate(text):
    lines = text.split('\n')
    k = rng.randrange(7)
    if k == 0 and text:
        b = bytearray(text.encode())
        for _ in range(rng.randint(1, 4)):
            b[rng.randrange(len(b))] = rng.randrange(256)
        return bytes(b)
    if k == 1 and len(lines) > 1:
        del lines[rng.randrange(len(lines))]
    elif k == 2:
        i = rng.randrange(len(lines)); lines.insert(i, lines[i])
    elif k in (3, 4):
        i = rng.randrange(len(lines)); l = lines[i]
        if ':' in l:
            head = l[:l.index(':') + 1]; lines[i] = head + ' ' + rng.choice(subs)
        else:
            lines[i] = l + rng.choice(subs)
    elif k == 5:
        i = rng.randrange(len(lines)); toks = lines[i].split()
        if toks:
            j = rng.randrange(len(toks)); toks[j] = rng.choice(subs); lines[i] = ' '.join(toks)
    else:
        i = rng.randrange(len(lines)); j = rng.randrange(len(lines)); lines[i], lines[j] = lines[j], lines[i]
    return '\n'.join(lines).encode()
counts = collections.Counter()
for n in range(N):
    src = rng.choice(ex); text = open(src).read()
    data = mutate(text)
    if rng.random() < 0.3: data = mutate(data.decode('utf-8', 'replace'))
    p = f'{out}/case_{seed}.yaml'; open(p, 'wb').write(data)
    cmd = rng.choice(['analyze', 'analyze', 'chained', 'synthesize'])
    try:
        r = subprocess.run([B, '--time-limit', '8', cmd, p], capture_output=True, timeout=20)
        rc = r.returncode
        bad = rc < 0 or rc == 3 or (rc == 2 and r.stderr.count(b'\n') != 1)
    except subprocess.TimeoutExpired:
        rc = 'hang'; bad = True; r = None
    counts[rc] += 1
    if bad:
        name = f'{out}/s{seed}_{n}_{cmd}_{rc}.yaml'
        open(name, 'wb').write(data)
        if r is not None: open(name + '.err', 'wb').write(r.stderr[-2000:])
print(dict(counts))
