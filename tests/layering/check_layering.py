#!/usr/bin/env python3
"""The repository's structure rules, checked on the source tree.

  check_layering.py includes ROOT        every #include of include/scole/<m>/, src/<m>/ and
      apps/<app>/ against the module table of README.md ("## Layout"): "scole/<n>/..." only if
      <n> is <m> or reachable from <m> through the table (edges marked "src only" from src/
      files and not passed on); a quoted include that is not "scole/..." must resolve, relative
      to the including file, to a file of its own module's src/<m>/ (a private header), and
      public headers include no such file and no third-party header (only Eigen and std).
  check_layering.py self-contained ROOT  no tracked file names a path outside the repository.

Each violation is printed as FILE:LINE: what; the exit code is 1 if there is any.
"""
import os
import re
import subprocess
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def module_table(root):
    """{module: (edges, src_only_edges)} from the README's Layout table."""
    text = open(os.path.join(root, "README.md"), encoding="utf-8").read()
    layout = text[text.index("## Layout"):]
    if "\n## " in layout:  # up to the next section
        layout = layout[:layout.index("\n## ")]
    table = {}
    for line in layout.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 3 or not re.fullmatch(r"`[\w/-]+`", cells[0]):
            continue
        edges, private = set(), set()
        for item in filter(None, (i.strip() for i in cells[2].split(","))):
            name = re.fullmatch(r"`([\w/-]+)`(\s*\(src only\))?", item)
            if not name:
                sys.exit(f"README.md: cannot read '{item}' in the row of {cells[0]}")
            (private if name.group(2) else edges).add(name.group(1))
        table[cells[0].strip("`")] = (edges, private)
    if not table:
        sys.exit("README.md: no module table in the Layout section")
    for module, (edges, private) in table.items():
        for n in (edges | private) - set(table):
            sys.exit(f"README.md: the row of {module} names {n}, which has no row")
    return table


def reachable(table, module):
    """The modules whose public headers `module`'s public headers may include."""
    seen, todo = set(), [module]
    while todo:
        for n in table[todo.pop()][0] - seen:
            seen.add(n)
            todo.append(n)
    return seen | {module}


def source_files(root, folder):
    for dirpath, _, names in os.walk(os.path.join(root, folder)):
        for n in sorted(names):
            if n.endswith((".hpp", ".cpp", ".h", ".cc")):
                yield os.path.join(dirpath, n)


def check_file(root, path, module, folder, public, allowed, src_only):
    rel = os.path.relpath(path, root)
    for number, line in enumerate(open(path, encoding="utf-8"), 1):
        m = INCLUDE.match(line)
        if not m:
            continue
        kind, name = m.groups()
        where = f"{rel}:{number}"
        if kind == "<":
            if public and not (name.startswith("Eigen/") or re.fullmatch(r"[a-z_]+", name)):
                yield f"{where}: public header of {module} includes <{name}> (Eigen and std only)"
        elif name.startswith("scole/"):
            target = name.split("/")[1] if name.count("/") > 1 else None  # None: scole/version.hpp
            if target is not None and target not in allowed:
                scope = " in its public headers" if target in src_only else ""
                yield f"{where}: {module} includes {name}: {module} may not include {target}{scope}"
        elif public:
            yield f'{where}: public header includes "{name}", which is not a public header'
        else:
            resolved = os.path.normpath(os.path.join(os.path.dirname(path), name))
            inside = resolved.startswith(os.path.join(root, folder) + os.sep)
            if not os.path.isfile(resolved) or not inside:
                whose = whose_header(root, resolved, name, folder)
                yield f'{where}: {module} includes "{name}", {whose}'


def whose_header(root, resolved, name, folder):
    """Names the module whose private header `name` is: found file-relative, or through src/."""
    src = os.path.join(root, "src")
    for path in (resolved, os.path.join(src, name)):
        if os.path.isfile(path) and path.startswith(src + os.sep):
            return os.path.relpath(path, src).split(os.sep)[0] + "'s private header"
    return f"not a file in {folder}/"


def check_includes(root):
    table = module_table(root)
    for module, (_, private) in table.items():
        public_ok = reachable(table, module)
        src_ok = public_ok.union(*(reachable(table, p) for p in private))
        if "/" in module:
            folders = [(module, False, src_ok)]
        else:
            folders = [(f"include/scole/{module}", True, public_ok),
                       (f"src/{module}", False, src_ok)]
        for folder, public, allowed in folders:
            for path in source_files(root, folder):
                yield from check_file(root, path, module, folder, public, allowed,
                                      src_ok - public_ok)
    for folder in ("include/scole", "src"):  # a folder without a row is a module nobody listed
        for d in sorted(os.listdir(os.path.join(root, folder))):
            if os.path.isdir(os.path.join(root, folder, d)) and d not in table:
                yield f"{folder}/{d}: a module without a row in README.md's Layout table"


def tracked_files(root):
    """git's files (tracked, or new and not ignored); outside a git checkout, all files but
    build trees."""
    git = subprocess.run(["git", "-C", root, "ls-files", "-z", "--cached", "--others",
                          "--exclude-standard"], capture_output=True)
    if git.returncode == 0:
        return sorted(filter(None, git.stdout.decode().split("\0")))
    files = []
    for dirpath, dirs, names in os.walk(root):
        dirs[:] = [d for d in dirs if not d.startswith(".") and d != "out"
                   and not os.path.exists(os.path.join(dirpath, d, "CMakeCache.txt"))]
        files += [os.path.relpath(os.path.join(dirpath, n), root) for n in names]
    return sorted(files)


def check_self_contained(root):
    # The shared notes beside the repository, or an absolute path under the machine's work
    # folder (the patterns are split so that this file does not match itself).
    outside = re.compile(rb"\.\./" + rb"shared/|(?:^|(?<=[\s\"'`=(<,:;\[]))/" + rb"work(?![\w.-])")
    for rel in tracked_files(root):
        path = os.path.join(root, rel)
        if not os.path.isfile(path):
            continue
        for number, line in enumerate(open(path, "rb"), 1):
            if outside.search(line):
                text = line.decode(errors="replace").strip()
                yield f"{rel}:{number}: points outside the repository: {text}"


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ("includes", "self-contained"):
        sys.exit(__doc__)
    check = check_includes if sys.argv[1] == "includes" else check_self_contained
    problems = list(check(os.path.abspath(sys.argv[2])))
    for p in problems:
        print(p)
    print(f"{sys.argv[1]}: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
