#!/usr/bin/env python3
"""Checks that every #include in the source tree goes down the layers, never up.

Layers, lowest first: sdk -> common -> data (dataset, trajectory, metrics, ...) -> power ->
boards -> run -> commands. A file may include its own layer and the layers below it. Every
folder under runner/, power/ and boards/ is placed in LAYERS; a folder missing there fails, so
a new folder has to be placed before it builds. Plugins (algorithms/<name>/) see only the SDK,
the code plugins share (algorithms/common/) and their own code; tests and benchmarks may
include anything, product code no test or plugin code.

Usage: check_layers.py <source dir>. Prints one line per violation; exit status 1 if any.
"""
import fnmatch
import os
import re
import sys

# Layer of each folder (or file pattern), most specific match wins. Sub-folders inherit.
LAYERS = {
    "include/slamperf": "sdk",
    "runner/common": "common",
    "runner/dataset": "data",
    "runner/trajectory": "data",
    "runner/metrics": "data",
    "runner/cloud": "data",
    "runner/convert": "data",
    "runner/generate": "data",
    "runner/summary": "data",
    "power/sysfs": "power",
    "power/sensor": "power",
    "power/ina231": "power",
    "power/ina3221": "power",
    "power/hwmon": "power",
    "power/rapl": "power",
    "power/sampler": "power",
    "power/attribution": "power",
    "power/papi": "power",
    "power/pinning": "power",
    "power/gpio": "power",
    "power/gpumem": "power",
    "power/cli": "commands",
    "boards/profile": "boards",
    "boards/detect": "boards",
    "boards/simulate": "boards",
    "boards/cli": "commands",
    "runner/run": "run",
    "runner/cli": "commands",
    "runner/deploy": "commands",
    "runner/sweep": "commands",
    "runner/explore": "commands",
    "runner/*/cmd_*.cpp": "commands",
    "report/*.cpp": "commands",
    "algorithms/common": "plugin-common",
    "algorithms/*": "plugin",
    "tests/support": "test-support",
    "tests/*": "test",
    "bench/*": "test",
}

# Product layers in order; "test-support" is linked into every test, so it stays at common.
ORDER = ["sdk", "common", "data", "power", "boards", "run", "commands"]
RANK = {name: i for i, name in enumerate(ORDER)}
RANK["test-support"] = RANK["common"]

# Include roots besides the repository root. The folder-relative roots of the old layout stay
# here until every include names its top folder; then this list is empty and a bare include
# (own folder or another root) fails.
INCLUDE_ROOTS = ["include"]
LEGACY_INCLUDE_ROOTS = []

# Where a bare include would have been found before, to say which path it should name.
OLD_LAYOUT_ROOTS = ["runner", "power", "boards", "tests"]

# Headers the build generates, with the folder whose layer they belong to.
GENERATED = {
    "slamperf/build_info.h": "runner/common",
    "kfusion_kernels_source.h": "algorithms/kfusion",
    "orb_kernels_source.h": "algorithms/sparse-orb",
}

CHECKED_TOPS = ["include", "runner", "power", "boards", "report", "algorithms", "tests", "bench"]
SOURCE_EXT = (".h", ".hpp", ".c", ".cc", ".cpp", ".cxx", ".inl")
INCLUDE_RE = re.compile(r'^\s*#\s*include\s*([<"])([^">]+)[">]')


def placement(rel):
    """(pattern, layer) of the most specific LAYERS entry for a repo-relative file path."""
    best = None
    for pattern, layer in LAYERS.items():
        if "." in os.path.basename(pattern):
            hit = fnmatch.fnmatchcase(rel, pattern)
        else:
            parts = rel.split("/")
            depth = pattern.count("/") + 1
            hit = len(parts) > depth and fnmatch.fnmatchcase("/".join(parts[:depth]), pattern)
        if hit:
            score = (1 if "." in os.path.basename(pattern) else 0, pattern.count("/"), len(pattern))
            if best is None or score > best[0]:
                best = (score, pattern, layer)
    return (best[1], best[2]) if best else (None, None)


def top_of(rel):
    return rel.split("/")[0] + "/"


def plugin_of(rel):
    parts = rel.split("/")
    return "/".join(parts[:2]) if parts[0] == "algorithms" and len(parts) > 2 else None


def plugin_roots(src, plugin):
    roots = []
    for dirpath, dirnames, _ in os.walk(os.path.join(src, plugin)):
        dirnames.sort()
        roots.append(os.path.relpath(dirpath, src).replace(os.sep, "/"))
    return roots


def resolve(src, rel, name, quoted, cache):
    """Returns (target, how) for an include; target None when it is not in the tree."""
    if name in GENERATED:
        return GENERATED[name] + "/" + os.path.basename(name), "generated"
    strict = not LEGACY_INCLUDE_ROOTS
    plugin = plugin_of(rel)
    here = os.path.dirname(rel)
    if quoted:
        own = os.path.normpath(os.path.join(here, name)).replace(os.sep, "/")
        if os.path.isfile(os.path.join(src, own)):
            return own, ("bare" if strict and not plugin and not name.startswith(top_of(own)) else
                         "own folder")
    roots = [""] + INCLUDE_ROOTS + LEGACY_INCLUDE_ROOTS
    # A plugin's (and its tests') headers come from the plugin's own include folders.
    folder = rel.split("/")
    owner = plugin or (
        "algorithms/" + folder[1]
        if folder[0] in ("tests", "bench") and os.path.isdir(os.path.join(src, "algorithms", folder[1]))
        else None)
    if owner:
        if owner not in cache:
            cache[owner] = plugin_roots(src, owner)
        roots = cache[owner] + roots
    found = []
    for root in roots:
        cand = os.path.normpath(os.path.join(root, name)).replace(os.sep, "/")
        if os.path.isfile(os.path.join(src, cand)) and cand not in found:
            found.append(cand)
    if not found and strict and quoted:
        for root in OLD_LAYOUT_ROOTS:
            cand = root + "/" + name
            if os.path.isfile(os.path.join(src, cand)):
                return cand, "bare"
    if not found:
        return None, None
    if len(found) > 1 and not owner:
        return found, "ambiguous"
    how = "root" if found[0] == name or found[0] == "include/" + name else "legacy root"
    if strict and how == "legacy root" and not (owner and found[0].startswith(owner + "/")):
        return found[0], "bare"
    return found[0], how


def check(src):
    problems = []
    cache = {}
    for top in CHECKED_TOPS:
        for dirpath, dirnames, filenames in os.walk(os.path.join(src, top)):
            dirnames[:] = sorted(d for d in dirnames if d != "fixtures")
            for fname in sorted(filenames):
                if not fname.endswith(SOURCE_EXT):
                    continue
                rel = os.path.relpath(os.path.join(dirpath, fname), src).replace(os.sep, "/")
                problems += check_file(src, rel, cache)
    return problems


def check_file(src, rel, cache):
    pattern, layer = placement(rel)
    if layer is None:
        return [f"{rel}: folder {os.path.dirname(rel)} has no layer; add it to LAYERS in "
                "tests/layers/check_layers.py"]
    problems = []
    with open(os.path.join(src, rel), encoding="utf-8", errors="replace") as f:
        lines = f.readlines()
    for number, line in enumerate(lines, 1):
        m = INCLUDE_RE.match(line)
        if not m:
            continue
        quoted, name = m.group(1) == '"', m.group(2)
        target, how = resolve(src, rel, name, quoted, cache)
        where = f"{rel}:{number}"
        if target is None:
            if quoted:
                problems.append(f"{where}: \"{name}\" is not in the tree")
            continue
        if how == "ambiguous":
            problems.append(f"{where}: \"{name}\" could be any of {', '.join(target)}")
            continue
        if how == "bare":
            problems.append(f"{where}: \"{name}\" must name its top folder: \"{target}\"")
        problems += check_edge(rel, layer, target, where)
    return problems


def check_edge(rel, layer, target, where):
    _, target_layer = placement(target)
    if target_layer is None:
        return []  # reported for the target file itself
    if layer == "plugin":
        if target_layer in ("sdk", "plugin-common") or plugin_of(target) == plugin_of(rel):
            return []
        return [f"{where}: plugin includes {target}; plugins see only include/slamperf and "
                "their own folder"]
    if layer == "plugin-common":
        if target_layer == "sdk" or plugin_of(target) == plugin_of(rel):
            return []
        return [f"{where}: plugins' common code includes {target}; it sees only include/slamperf and itself"]
    if layer == "test":
        return []
    if layer == "test-support":
        if target_layer == "test-support" or RANK[target_layer] <= RANK["common"]:
            return []
        return [f"{where}: test support (linked into every test) includes {target}"]
    if target_layer in ("test", "test-support"):
        return [f"{where}: product code includes test code {target}"]
    if target_layer in ("plugin", "plugin-common"):
        return [f"{where}: includes plugin code {target}"]
    if RANK[target_layer] > RANK[layer]:
        return [f"{where}: {layer} layer includes {target} from the {target_layer} layer above it"]
    return []


def main():
    if len(sys.argv) != 2:
        print("usage: check_layers.py <source dir>", file=sys.stderr)
        return 2
    problems = check(sys.argv[1])
    for p in problems:
        print(p)
    print(f"{len(problems)} include problem(s)" if problems else "includes follow the layers")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
