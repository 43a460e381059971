"""Stage the broad GenCase set: every <casedef> xml under examples/ of the given mirrors (git
directories), with the files of its example folder that it names, deduplicated by content.
Usage: stage.py WORKDIR TAG=OWNER/REPO=GITDIR ...  ->  WORKDIR/src/<tag>_<group>_<stem>/, staged.tsv, origin.tsv"""
import subprocess, os, re, hashlib, sys
work = sys.argv[1]; os.makedirs(work, exist_ok=True); os.chdir(work)
trees = [tuple(a.split("=", 2)) for a in sys.argv[2:]]
origin = open("origin.tsv", "w")
skip_ext = ('.dat', '.pdf','.mp4','.png','.jpg','.gif','.avi','.bat','.sh','.lnk','.exe','.ods','.xlsx','.docx')
seen = {}
rows = []
for tag, gh, repo in trees:
    commit = subprocess.run(["git", "-C", repo, "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
    files = subprocess.run(['git','-C',repo,'ls-tree','-r','-l','HEAD','examples'],capture_output=True,text=True).stdout.splitlines()
    ent = {}
    for l in files:
        meta, path = l.split('\t',1)
        ent[path] = (int(meta.split()[3]) if meta.split()[3].isdigit() else 0)
    for path in sorted(ent):
        if not path.endswith('.xml'): continue
        base = os.path.basename(path)
        if 'aterial' in base or '_out/' in path: continue
        try:
            txt = subprocess.run(['git','-C',repo,'show','HEAD:'+path],capture_output=True,check=True).stdout
        except subprocess.CalledProcessError:
            continue
        if b'<casedef' not in txt: continue
        d = os.path.dirname(path)
        # referenced files: any quoted token that names a file in the same example dir tree
        siblings = [p for p in ent if p.startswith(d+'/') and p != path and not p.lower().endswith(skip_ext) and '_out/' not in p]
        refs = []
        t = txt.decode('latin-1')
        for s in siblings:
            rel = s[len(d)+1:]
            if re.search(re.escape(os.path.basename(rel)), t, re.I):
                refs.append(rel)
        h = hashlib.sha1(txt)
        for r in refs:
            h.update(subprocess.run(['git','-C',repo,'show','HEAD:'+d+'/'+r],capture_output=True).stdout)
        key = h.hexdigest()
        stem = base[:-8] if base.endswith('_Def.xml') else base[:-4]
        name = f"{tag}_{d.split('/')[1]}_{stem}"
        if key in seen:
            rows.append((name, 'dup-of', seen[key], 0)); continue
        seen[key] = name
        origin.write(f"{name}\t{gh}@{commit[:12]}:{path}\n")
        out = os.path.join('src', name); os.makedirs(out, exist_ok=True)
        open(os.path.join(out, stem + '_Def.xml'),'wb').write(txt)
        size = 0
        for r in refs:
            b = subprocess.run(['git','-C',repo,'show','HEAD:'+d+'/'+r],capture_output=True).stdout
            os.makedirs(os.path.dirname(os.path.join(out,r)) or out, exist_ok=True)
            open(os.path.join(out, r),'wb').write(b); size += len(b)
        rows.append((name, 'staged', stem, size))
with open('staged.tsv','w') as f:
    for r in rows: f.write('\t'.join(map(str,r))+'\n')
print(len([r for r in rows if r[1]=='staged']), 'staged', len([r for r in rows if r[1]=='dup-of']), 'dups')
