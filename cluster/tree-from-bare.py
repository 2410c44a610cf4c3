#!/usr/bin/env python3
"""Writes the files of a commit of a bare git repository into a folder (docs/install.md).

    tree-from-bare.py GITDIR REV DEST

A mirror may lack a few large blobs (images, test data): those files are left out and named.
Submodules (gitlinks) are left as empty folders and named with their commits. Exit status 2
for a GITDIR that is no git repository or a REV it lacks."""
import os
import subprocess
import sys


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: tree-from-bare.py GITDIR REV DEST")
    gitdir, rev, dest = sys.argv[1:4]
    git = ["git", "--git-dir", gitdir]
    listing = subprocess.run(git + ["ls-tree", "-r", "-z", "--full-tree", rev],
                             capture_output=True)
    if listing.returncode != 0:
        print(f"tree-from-bare.py: {gitdir} has no {rev}: "
              f"{listing.stderr.decode().strip()}", file=sys.stderr)
        sys.exit(2)
    entries = []
    for line in listing.stdout.split(b"\0"):
        if line:
            meta, path = line.split(b"\t", 1)
            mode, kind, sha = meta.decode().split()
            entries.append((mode, kind, sha, path.decode()))

    batch = subprocess.Popen(git + ["cat-file", "--batch"], stdin=subprocess.PIPE,
                             stdout=subprocess.PIPE)
    missing, submodules, written = [], [], 0
    for mode, kind, sha, path in entries:
        target = os.path.join(dest, path)
        if kind == "commit":
            submodules.append((path, sha))
            os.makedirs(target, exist_ok=True)
            continue
        batch.stdin.write((sha + "\n").encode())
        batch.stdin.flush()
        header = batch.stdout.readline().split()
        if header[-1] == b"missing":
            missing.append(path)
            continue
        data = batch.stdout.read(int(header[2]))
        batch.stdout.read(1)  # the newline after each object
        os.makedirs(os.path.dirname(target) or ".", exist_ok=True)
        if os.path.lexists(target):
            os.remove(target)
        if mode == "120000":
            os.symlink(data.decode(), target)
        else:
            with open(target, "wb") as out:
                out.write(data)
            os.chmod(target, 0o755 if mode == "100755" else 0o644)
        written += 1
    batch.stdin.close()
    batch.wait()
    print(f"{rev}: {written} files written into {dest}, {len(missing)} missing")
    for path in missing:
        print(f"  missing: {path}")
    for path, sha in submodules:
        print(f"  submodule not filled: {path} at {sha}")


main()
