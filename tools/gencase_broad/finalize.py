"""finalize.py WORKDIR: compat-tests/data/gencase_broad from the staged inputs and GenCase's
outputs (results.tsv, origin.tsv = name TAB repo@commit:path). Then the fingerprints:
RSPH_BROAD_PRINTS=WORKDIR/src cargo test --release -p compat-tests --test gencase_broad -- write_broad_fingerprints"""
import os, shutil, re, sys
D = os.path.join(os.path.dirname(os.path.abspath(__file__)), '../../compat-tests/data/gencase_broad')
os.chdir(sys.argv[1])
origin = dict(l.rstrip('\n').split('\t') for l in open('origin.tsv'))
res = {}
for l in open('results.tsv'):
    c = l.rstrip('\n').split('\t')
    if len(c) >= 4: res[c[0]] = c
rows = []
for name in sorted(os.listdir('src')):
    if name not in res: continue
    _, rc, np, secs = res[name]
    s = os.path.join('src', name)
    stem = [f for f in os.listdir(s) if f.endswith('_Def.xml')][0][:-8]
    out = os.path.join(s, 'out')
    have_xml = os.path.exists(os.path.join(out, stem + '.xml')) and os.path.exists(os.path.join(out, stem + '.bi4'))
    log = open(os.path.join(s, 'gencase_stdout.txt'), errors='replace').read()
    if rc == '0' and have_xml: status = 'ok'
    elif rc == '124': status = 'timeout'
    else:
        m = re.search(r'\*\*\* (Exception[^\n]*\n[^\n]*)', log) or re.search(r'(Error[^\n]*)', log)
        status = 'failed: ' + (m.group(1).replace('\n', ' ').replace('\t', ' ').strip()[:200] if m else f'rc {rc}')
    t = os.path.join(D, name)
    if os.path.exists(t): shutil.rmtree(t)
    shutil.copytree(s, t, ignore=shutil.ignore_patterns('out', 'gencase_stdout.txt'))
    g = os.path.join(t, 'gencase'); os.makedirs(g)
    for ext in ('.xml', '.out'):
        f = os.path.join(out, stem + ext)
        if os.path.exists(f): shutil.copy(f, g)
    if status != 'ok':
        open(os.path.join(g, 'gencase_stdout.txt'), 'w').write(log[-3000:])
    rows.append((name, origin.get(name, '?'), status, np, secs))
with open(os.path.join(D, 'SUMMARY.tsv'), 'w') as f:
    f.write('case\torigin\tstatus\tnp\tgencase_s\n')
    for r in rows: f.write('\t'.join(r) + '\n')
print(len(rows), 'rows;', sum(r[2]=='ok' for r in rows), 'ok')
