#!/usr/bin/env python3
"""Scene fuzzer: mutates the committed scenes and sampled data files and runs `quench check` and
`quench run` on them under a time limit.

A case fails when quench crashes (a signal, an exit code outside 0/2/3, "terminate called" and the
like), hangs (the per-case timeout), exits 0 with NaN, inf or "undecided" in its results or on the
console, refuses the input (exit 2) without naming a key (or file:line for a TOML syntax error, or
the cost for a refusal by cost), or leaves a staging folder behind. The same seed gives the same
cases; a time budget only cuts the sequence short. Failing cases are shrunk and written to --found;
--replay runs every scene of a corpus directory (the committed cases, all expected to pass).

Standard library only (python3 is all scripts/setup.sh installs). Usage: see --help and
docs/guide/errors.md ("The scene fuzzer").
"""
import argparse
import json
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

EXIT_CODES = {0, 2, 3}  # ok, refused, incomplete (130 needs a signal, which the fuzzer never sends)
CRASH_TEXT = ("terminate called", "Assertion", "Segmentation", "core dumped", "AddressSanitizer",
              "runtime error:", "std::bad_alloc", "Aborted", "stack smashing")
BAD_TOKEN = re.compile(r"(?<![\w.])(-?nan|[-+]?inf(inity)?|undecided)(?![\w])", re.IGNORECASE)
KEY_NAMED = re.compile(r"key '[^']+'")
SYNTAX_AT = re.compile(r":\d+: TOML syntax error")
COST_NAMED = re.compile(r"is estimated at .*rerun with --yes")
NOTHING_ASKED = "the scene asks for nothing: add at least one of"
# Sections whose computing time the cost estimate does not model, so that QUENCH_MAX_SECONDS would
# not bound their runs; their scenes are only checked unless --run-uncosted. None now: every
# section has a cost hook (src/app/sections/*.cpp). Kept so that a new section can be listed.
UNCOSTED = re.compile(r"(?!x)x")


# ---------------------------------------------------------------------------------------------
# Seeds: committed scenes, and sampled-data fixtures (a scene plus the CSV files it reads).

@dataclass
class Seed:
    name: str                                   # file name of the scene
    text: str
    files: dict = field(default_factory=dict)   # companion data files: name -> text


def load_seeds(dirs):
    seeds = []
    for d in dirs:
        if not os.path.isdir(d):
            continue
        for name in sorted(os.listdir(d)):
            if not name.endswith(".toml"):
                continue
            text = read_text(os.path.join(d, name))
            files = {}
            for ref in re.findall(r'^\s*file\s*=\s*"([^"/]+)"', text, re.MULTILINE):
                if os.path.isfile(os.path.join(d, ref)):
                    files[ref] = read_text(os.path.join(d, ref))
            seeds.append(Seed(name, text, files))
    return seeds


def read_text(path):
    with open(path, "rb") as f:
        return f.read().decode("utf-8", errors="surrogateescape")


def write_text(path, text):
    with open(path, "wb") as f:
        f.write(text.encode("utf-8", errors="surrogateescape"))


# ---------------------------------------------------------------------------------------------
# The ranges the scene reference states ("in [8, 100000]", "> 0"): the numbers at and beyond them.

def load_bounds(quench):
    """section.key -> the numbers in its 'allowed' column of `quench scene-reference`."""
    out = subprocess.run([quench, "scene-reference"], capture_output=True, text=True, timeout=60).stdout
    bounds, section = {}, ""
    for line in out.splitlines():
        m = re.match(r"## \[+([\w.]+)\]+", line)
        if m:
            section = m.group(1)
            continue
        cells = [c.strip() for c in line.split("|")]
        if len(cells) > 5 and cells[1].startswith("`"):
            allowed = cells[4].replace("10^7", "1e7").replace("2 pi", "6.283185307179586")
            nums = [float(x) for x in re.findall(r"(?<![\w.])\d+(?:\.\d+)?(?:e[-+]?\d+)?", allowed)]
            if nums:
                bounds.setdefault(section + "." + cells[1].strip("`"), set()).update(nums)
    return bounds


def near(x):
    """x itself and the numbers just inside and outside it."""
    out = [x, -x, x + 1, x - 1, x * (1 + 1e-12), x * (1 - 1e-12)]
    if x == int(x) and abs(x) < 2**62:
        out += [int(x), int(x) + 1, int(x) - 1]
    return out


# ---------------------------------------------------------------------------------------------
# TOML text: assignment lines and the table each sits in (enough for the committed scenes).

ASSIGN = re.compile(r"^(\s*)([A-Za-z0-9_\-\"'.]+)(\s*=\s*)(.*)$")
HEADER = re.compile(r"^\s*\[\[?\s*([A-Za-z0-9_.\-]+)\s*\]\]?")


def assignments(lines):
    """(index, table, key, value) of each one-line `key = value`."""
    out, table = [], ""
    for i, line in enumerate(lines):
        h = HEADER.match(line)
        if h:
            table = h.group(1)
            continue
        m = ASSIGN.match(line)
        if m and not line.lstrip().startswith("#"):
            value = strip_comment(m.group(4))
            if value and balanced(value):
                out.append((i, table, m.group(2).strip("\"'"), value))
    return out


def strip_comment(value):
    in_str = False
    for j, c in enumerate(value):
        if c == '"':
            in_str = not in_str
        elif c == "#" and not in_str:
            return value[:j].strip()
    return value.strip()


def balanced(value):
    return value.count("[") == value.count("]") and value.count("{") == value.count("}")


def toml_number(x):
    if isinstance(x, int):
        return str(x)
    if x != x:
        return "nan"
    if x in (float("inf"), float("-inf")):
        return "inf" if x > 0 else "-inf"
    return repr(float(x))


def numbers_in(value):
    return [float(v) for v in re.findall(r"-?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?", value)]


SPECIAL_NUMBERS = ["0", "-0.0", "-1", "1", "1e308", "-1e308", "1e-308", "5e-324", "nan", "-nan",
                   "inf", "-inf", "+inf", "9223372036854775807", "-9223372036854775808", "2147483648",
                   "-2147483649", "4294967296", "1e19", "0.5"]
OTHER_TYPES = ['"text"', '""', "true", "false", "[]", "[[]]", '["a", "b"]', "{ x = 1 }", "1979-05-27",
               "07:32:00", "1979-05-27T07:32:00Z", "[1, 2.5]", "[nan, 1]", '"' + "x" * 300 + '"',
               '"../escape"', '"a/b"', '"."', '".."', '"name with space"', '"\\u0000"', '"caf\u00e9"']


# ---------------------------------------------------------------------------------------------
# Mutations. Each draws its random choices when made and applies them to any text the same way
# (picks are fractions of whatever lines there are), so the shrinker can drop one and re-apply
# the others.

@dataclass
class Mutation:
    kind: str
    target: str          # "scene" or the name of a data file
    picks: tuple         # fractions in [0, 1) and small integers drawn when the case was made

    def describe(self):
        return f"{self.kind}({self.target})"


def pick(seq, frac):
    return seq[min(int(frac * len(seq)), len(seq) - 1)] if seq else None


def new_value(table, key, value, bounds, frac):
    """A new value for `key = value`: another type, a special number, or (most of the time for a
    number: such values pass the type checks and reach the validation and the run) one derived
    from the value and the range the reference states: at and beyond its ends, scaled, an array
    of another shape or size."""
    numeric = bool(numbers_in(value)) and not value.startswith('"')
    types, special = (0.05, 0.25) if numeric else (0.2, 0.45)
    if frac < types:
        return pick(OTHER_TYPES, frac / types)
    if frac < special:
        return pick(SPECIAL_NUMBERS, (frac - types) / (special - types))
    return pick(derived_values(table, key, value, bounds) or SPECIAL_NUMBERS, (frac - special) / (1 - special))


def derived_values(table, key, value, bounds):
    out = []
    for b in sorted(bounds.get(f"{table}.{key}", ())):
        out += [toml_number(x) for x in near(b)]
    nums = numbers_in(value)
    if value.startswith("["):
        out += array_variants(value, nums)
    elif nums:
        x = nums[0]
        scaled = (x * 1e10, x / 1e10, -x, x * 1000, x / 1000, x * 1e300, x * 1e-300, float(x), x + 1e-9)
        out += [toml_number(y) for y in scaled if abs(y) < 1e308]
        out += [str(int(x)) if abs(x) < 1e18 else "1", toml_number(x) + "0"]
    if key == "file":
        out += ['"/dev/null"', '"/dev/zero"', '"."', '"missing.csv"', '""', '"/"']
    return out


def array_variants(value, nums):
    out = ["[" + value + "]", value.replace("[", "[[", 1) + "]", "[" + "[" * 50 + "1" + "]" * 51]
    if nums:
        big = [toml_number(nums[0])] * 100000
        out += ["[" + ", ".join(big) + "]", "[" + toml_number(nums[0]) + "]",
                "[" + ", ".join(toml_number(x * 1000) for x in nums) + "]",
                "[" + ", ".join(toml_number(-x) for x in nums) + "]",
                "[" + ", ".join(toml_number(x) for x in reversed(nums)) + "]",
                "[" + ", ".join(["100000"] * len(nums)) + "]", "[" + ", ".join(["2147483647"] * len(nums)) + "]",
                "[" + ", ".join(toml_number(x) for x in nums + nums) + "]"]
    return out


def mutate_scene(kind, text, picks, bounds):
    lines = text.split("\n")
    sites = assignments(lines)
    headers = [i for i, line in enumerate(lines) if HEADER.match(line)]
    a, b = picks[0], picks[1]
    site = pick(sites, a)
    if kind == "set_value" and site:
        numeric = [x for x in sites if numbers_in(x[3]) and not x[3].startswith('"')]
        if numeric and picks[2] % 10 < 7:  # numbers mostly: they reach the validation and the run
            site = pick(numeric, a)
        i, table, key, value = site
        m = ASSIGN.match(lines[i])
        lines[i] = m.group(1) + m.group(2) + m.group(3) + new_value(table, key, value, bounds, b)
    elif kind == "delete_key" and site:
        del lines[site[0]]
    elif kind == "duplicate_key" and site:
        i, table, key, value = site
        extra = lines[i] if b < 0.5 else f"{key} = {new_value(table, key, value, bounds, 2 * b - 1)}"
        lines.insert(i + 1, extra)
    elif kind == "unknown_key":
        at = pick(headers, a)
        lines.insert(at + 1 if at is not None else 0, pick(["fuzz_unknown = 1", "Zeta = 0.1", "law = 1",
                                                            '"" = 1', "a.b.c = 2", "shape = \"sine\""], b))
    elif kind == "unknown_table":
        lines += [pick(["[fuzz_unknown]", "[system.extra]", "[[table]]", "[map.cells]", "[[waveform.x]]",
                        "[simulate.fuzz]", "[[scene]]", "[\"\"]"], a), "x = 1"]
    elif kind in ("delete_table", "duplicate_table") and headers:
        start = pick(headers, a)
        end = next((h for h in headers if h > start), len(lines))
        block = lines[start:end]
        lines[start:end] = [] if kind == "delete_table" else block + block
    else:
        return mutate_bytes(kind, text, picks)
    return "\n".join(lines)


def mutate_bytes(kind, text, picks):
    """Mutations of any text, scene or data file."""
    a, b, n = picks
    if kind == "truncate":
        return text[:int(a * len(text))]
    if kind == "empty":
        return ""
    if kind == "random_bytes":
        rng = random.Random(n)
        data = bytes(rng.randrange(256) for _ in range(1 + n % 16))
        at = int(a * len(text))
        junk = data.decode("utf-8", errors="surrogateescape")
        return text[:at] + junk + (text[at + len(junk):] if b < 0.5 else text[at:])
    return text


CSV_VALUES = ["nan", "inf", "-inf", "1e308", "-1e308", "1e-308", "5e-324", "0", "x", "", "1,2", "0x10",
              "1e400", "+1", "--1", " ", "1e150", "1e-150", "1e151", "9e-151"]


def mutate_csv(kind, text, picks):
    lines = text.split("\n")
    rows = [i for i, line in enumerate(lines) if line.strip() and not line.lstrip().startswith("#")]
    a, b, n = picks
    row = pick(rows, a)
    if kind == "csv_value" and row is not None:
        fields = re.split(r"([,; \t]+)", lines[row])
        j = 2 * int(b * ((len(fields) + 1) // 2))
        fields[min(j, len(fields) - 1)] = pick(CSV_VALUES, (n % 97) / 97)
        lines[row] = "".join(fields)
    elif kind == "csv_delete_row" and row is not None:
        del lines[row]
    elif kind == "csv_duplicate_row" and row is not None:
        lines.insert(row + 1, lines[row])
    elif kind == "csv_huge":
        lines = huge_csv(lines, rows, 10 ** (3 + n % 4))
    elif kind == "csv_scale" and rows:
        factor = pick([1e150, 1e-150, 1e300, 1e-300, -1, 0], b)
        lines = [scale_fields(line, factor) if i in rows else line for i, line in enumerate(lines)]
    else:
        return mutate_bytes(kind, text, picks)
    return "\n".join(lines)


def huge_csv(lines, rows, count):
    """`count` rows of equally spaced times (so the file stays valid if the rest was) and values."""
    first = lines[rows[0]] if rows else ""
    two = len(re.split(r"[,; \t]+", first.strip())) >= 2
    header = [first] if first and not numbers_in(first) else []
    value = lambda i: ((i * 7919) % 1000) / 1000.0 - 0.5
    if two:
        return header + [f"{i / (count - 1) * 3.141592653589793!r},{value(i)!r}" for i in range(count)]
    return header + [repr(value(i)) for i in range(count)]


def scale_fields(line, factor):
    return re.sub(r"-?\d+(?:\.\d*)?(?:[eE][-+]?\d+)?", lambda m: toml_number(float(m.group(0)) * factor), line)


SCENE_KINDS = ["set_value"] * 8 + ["delete_key"] * 2 + ["duplicate_key", "unknown_key", "unknown_table",
                                                      "delete_table", "duplicate_table", "truncate",
                                                      "random_bytes", "empty"]
CSV_KINDS = ["csv_value"] * 4 + ["csv_delete_row", "csv_duplicate_row", "csv_huge", "csv_scale", "truncate",
                                 "random_bytes", "empty"]


def make_mutation(rng, seed):
    """A scene mutation, or one of a data file when the seed has one (half the time)."""
    picks = (rng.random(), rng.random(), rng.randrange(1 << 30))
    if seed.files and rng.random() < 0.5:
        return Mutation(rng.choice(CSV_KINDS), rng.choice(sorted(seed.files)), picks)
    kind = rng.choice(SCENE_KINDS)
    if kind == "empty" and rng.random() < 0.8:  # an empty file says little after the first few
        kind = "set_value"
    return Mutation(kind, "scene", picks)


def apply_mutations(seed, mutations, bounds):
    text, files = seed.text, dict(seed.files)
    for m in mutations:
        if m.target == "scene":
            text = mutate_scene(m.kind, text, m.picks, bounds)
        else:
            files[m.target] = mutate_csv(m.kind, files[m.target], m.picks)
    return text, files


# ---------------------------------------------------------------------------------------------
# Running quench: its own process group (killed whole on timeout), a memory limit (so a runaway
# allocation ends as an error, not as the machine's out-of-memory killer), no stdin.

@dataclass
class Proc:
    rc: int
    out: str
    err: str
    timed_out: bool
    seconds: float


def limit_memory():
    import resource
    resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def run_quench(argv, cwd, env, timeout):
    start = time.monotonic()
    p = subprocess.Popen(argv, cwd=cwd, env=env, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, start_new_session=True, preexec_fn=limit_memory)
    try:
        out, err = p.communicate(timeout=timeout)
        timed_out = False
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, err = p.communicate()
        timed_out = True
    decode = lambda b: b.decode("utf-8", errors="replace")
    return Proc(p.returncode, decode(out), decode(err), timed_out, time.monotonic() - start)


def process_failures(step, proc):
    """Crash, hang, and refusals that name nothing."""
    if proc.timed_out:
        return [f"hang: {step} still running after {proc.seconds:.0f} s"]
    text = proc.out + proc.err
    for t in CRASH_TEXT:
        if t in text:
            return [f"crash: {step} printed '{t}' (exit {proc.rc}): {first_error(proc)}"]
    if proc.rc < 0:
        return [f"crash: {step} killed by signal {-proc.rc}: {first_error(proc)}"]
    if proc.rc not in EXIT_CODES:
        return [f"crash: {step} exit {proc.rc} (not 0, 2 or 3): {first_error(proc)}"]
    if proc.rc == 2 and not names_key(proc.err):
        return [f"unnamed refusal: {step} exit 2 names no key: {first_error(proc)}"]
    return []


def names_key(err):
    return bool(KEY_NAMED.search(err) or SYNTAX_AT.search(err) or COST_NAMED.search(err) or NOTHING_ASKED in err)


def first_error(proc):
    lines = [line for line in proc.err.splitlines() if line.startswith("error")] or proc.err.splitlines() or [""]
    return lines[0][:300]


def json_failures(path):
    """NaN/inf tokens anywhere, "undecided" or "nan" in a value of the outputs (the inputs and the
    description echo what the scene said, which may be anything)."""
    bad = []

    def constant(name):
        bad.append(f"{name} in {os.path.basename(path)}")
        return None

    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f, parse_constant=constant)
    except ValueError as e:
        return [f"bad results: {os.path.basename(path)} is not JSON: {e}"]
    for where, value in walk(data, ""):
        if where.startswith(("inputs", "description", "scene_file", "warnings")):
            continue
        if isinstance(value, str) and BAD_TOKEN.fullmatch(value.split(" (")[0].strip()):
            bad.append(f"'{value[:60]}' at {where}")
    return [f"bad results: exit 0 with {b}" for b in bad[:3]]


def walk(node, where):
    if isinstance(node, dict):
        for k, v in node.items():
            yield from walk(v, f"{where}.{k}" if where else k)
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from walk(v, f"{where}[{i}]")
    else:
        yield where, node


def csv_failures(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        for n, line in enumerate(f, 1):
            if line.startswith("#"):
                continue
            for cell in line.rstrip("\n").split(","):
                if BAD_TOKEN.fullmatch(cell.strip().strip('"')):
                    return [f"bad results: exit 0 with '{cell.strip()}' in {os.path.basename(path)}:{n}"]
    return []


def console_failures(proc, scene_text):
    """A NaN, inf or undecided on the console that the scene's own text does not explain."""
    for line in proc.out.splitlines():
        m = BAD_TOKEN.search(line)
        if m and m.group(0).lower() not in scene_text.lower() and "undecided 0" not in line:
            return [f"bad results: exit 0 with '{m.group(0)}' on the console: {line.strip()[:200]}"]
    return []


def results_failures(out_dir, name, proc, scene_text):
    bad = []
    if proc.rc == 0:
        for root, _, files in os.walk(os.path.join(out_dir, name)):
            for f in sorted(files):
                if f == "result.json":
                    bad += json_failures(os.path.join(root, f))
                elif f.endswith(".csv"):
                    bad += csv_failures(os.path.join(root, f))
        bad += console_failures(proc, scene_text)
    return bad + leftover_failures(out_dir, name if proc.rc in (0, 3) else None)


def leftover_failures(out_dir, name):
    """After a run only <out>/<name>/ may exist (and nothing after a refusal); no staging folder,
    no .tmp file anywhere below."""
    entries = sorted(os.listdir(out_dir)) if os.path.isdir(out_dir) else []
    extra = [e for e in entries if e != name]
    for root, dirs, files in os.walk(out_dir):
        extra += [os.path.relpath(os.path.join(root, x), out_dir) for x in dirs + files if x.endswith(".tmp")]
    return [f"left behind: {', '.join(sorted(set(extra))[:3])}"] if extra else []


# ---------------------------------------------------------------------------------------------
# One case: the scene and its data files in a fresh folder, `quench check`, then `quench run` if
# check accepted it.

@dataclass
class Outcome:
    check: int = None
    run: int = None
    failures: list = field(default_factory=list)
    note: str = ""   # the first error line, for --verbose

    def label(self):
        if self.run is None:
            return f"check {self.check}" + (", not run (uncosted)" if self.check == 0 else "")
        return f"check {self.check}, run {self.run}"


def quench_env(opts):
    env = dict(os.environ)
    env["QUENCH_MAX_SECONDS"] = str(opts.max_seconds)  # never start a long run: refused by cost
    env["QUENCH_MAX_MB"] = "50"
    env.pop("QUENCH_HOME", None)
    return env


def run_case(opts, scene_name, text, files):
    with tempfile.TemporaryDirectory(prefix="quench-fuzz-") as tmp:
        case_dir, out_dir = os.path.join(tmp, "case"), os.path.join(tmp, "out")
        os.mkdir(case_dir)
        os.mkdir(out_dir)
        write_text(os.path.join(case_dir, scene_name), text)
        for name, data in files.items():
            write_text(os.path.join(case_dir, name), data)
        before = sorted(os.listdir(case_dir))
        env = quench_env(opts)
        check = run_quench([opts.quench, "check", scene_name], case_dir, env, opts.timeout)
        result = Outcome(check=check.rc, failures=process_failures("check", check), note=first_error(check))
        if check.rc == 0 and not result.failures and (opts.run_uncosted or not UNCOSTED.search(text)):
            name = re.search(r"ok: scene '(.*)', law", check.out)
            run = run_quench([opts.quench, "run", scene_name, "--out", out_dir, "-q"] +
                             ([] if opts.plots else ["--no-plots"]), case_dir, env, opts.timeout)
            result.run, result.note = run.rc, first_error(run)
            result.failures += process_failures("run", run)
            if not run.timed_out:
                result.failures += results_failures(out_dir, name.group(1) if name else "", run, text)
        if sorted(os.listdir(case_dir)) != before:
            result.failures.append("left behind: quench wrote beside the scene")
        return result


# ---------------------------------------------------------------------------------------------
# Shrinking: drop the mutations that do not matter, then the lines, while the same kind of
# failure remains.

def signature(outcome):
    """The kind of the first failure and the step it was met in: "crash check", "hang run", ..."""
    if not outcome.failures:
        return None
    kind, rest = outcome.failures[0].split(":", 1)
    return kind + " " + rest.split()[0]


def shrink(opts, case, outcome, bounds):
    want, deadline = signature(outcome), time.monotonic() + opts.shrink_seconds
    budget = [opts.shrink_runs if not want.startswith("hang") else 2]

    def fails(text, files):
        if time.monotonic() > deadline:  # a bounded CI run ends in time, with a less shrunk case
            budget[0] = 0
            return False
        return signature(run_case(opts, case.scene_name, text, files)) == want

    muts = list(case.mutations)
    for m in list(muts):
        if len(muts) > 1 and budget[0] > 0:
            budget[0] -= 1
            trial = [x for x in muts if x is not m]
            if fails(*apply_mutations(case.seed, trial, bounds)):
                muts = trial
    text, files = apply_mutations(case.seed, muts, bounds)
    text = shrink_lines(text, lambda t: fails(t, files), budget)
    for name in sorted(files):
        files[name] = shrink_lines(files[name], lambda d: fails(text, {**files, name: d}), budget)
    return muts, text, files


def shrink_lines(text, fails, budget):
    """Delete chunks of lines, halving the chunk when none can go (ddmin, one pass per size)."""
    lines = text.split("\n")
    chunk = max(1, len(lines) // 2)
    while chunk >= 1 and budget[0] > 0:
        i = 0
        while i < len(lines) and budget[0] > 0:
            trial = lines[:i] + lines[i + chunk:]
            budget[0] -= 1
            if trial and fails("\n".join(trial)):
                lines = trial
            else:
                i += chunk
        chunk //= 2
    return "\n".join(lines)


def save_case(found_dir, case, muts, text, files, outcome):
    """The shrunk case as <id>.toml (and <id>.<ext> data files it reads), with what it found on top."""
    os.makedirs(found_dir, exist_ok=True)
    kind = outcome.failures[0].split(":")[0].replace(" ", "_")
    ident = f"{kind}-{os.path.splitext(case.seed.name)[0]}-s{case.run_seed}-c{case.number}"
    renamed = {}
    files = {n: d for n, d in files.items() if n in text}  # the shrunk scene may no longer read it
    for name, data in files.items():
        new = f"{ident}{os.path.splitext(name)[1] or '.dat'}" if len(files) == 1 else f"{ident}-{name}"
        text = re.sub(r'(file\s*=\s*")' + re.escape(name) + '"', lambda m: m.group(1) + new + '"', text)
        renamed[new] = data
    header = [f"# fuzz: found: {f}" for f in outcome.failures[:3]]
    header += [f"# fuzz: from {case.seed.name}, fuzz_scenes.py --seed {case.run_seed}, case {case.number}; "
               f"mutations: {', '.join(m.describe() for m in muts)}"]
    write_text(os.path.join(found_dir, ident + ".toml"), "\n".join(header) + "\n" + text)
    for name, data in renamed.items():
        write_text(os.path.join(found_dir, name), data)
    return os.path.join(found_dir, ident + ".toml")


# ---------------------------------------------------------------------------------------------
# The runs: generated cases (a seed and a count or time budget) and the replay of a corpus.

@dataclass
class Case:
    number: int
    run_seed: int
    seed: Seed
    mutations: list

    @property
    def scene_name(self):
        return self.seed.name


def generate(rng, seeds, run_seed, number):
    seed = rng.choice(seeds)
    count = rng.choice([1, 1, 1, 2, 2, 3])  # one mutation most often: two refusals mostly hide each other
    return Case(number, run_seed, seed, [make_mutation(rng, seed) for _ in range(count)])


class Tally:
    def __init__(self):
        self.cases, self.failures, self.by_exit = 0, [], {}

    def add(self, outcome):
        self.cases += 1
        self.by_exit[outcome.label()] = self.by_exit.get(outcome.label(), 0) + 1
        self.failures += outcome.failures

    def line(self, what, seconds):
        counts = "; ".join(f"{k}: {v}" for k, v in sorted(self.by_exit.items()))
        return f"fuzz: {what}: {self.cases} cases in {seconds:.0f} s ({counts}): {len(self.failures)} failure(s)"


def fuzz(opts, seeds, bounds):
    from concurrent.futures import ThreadPoolExecutor
    rng, tally, start = random.Random(opts.seed), Tally(), time.monotonic()
    cases = (generate(rng, seeds, opts.seed, n) for n in range(1, opts.cases + 1))
    with ThreadPoolExecutor(max_workers=opts.jobs) as pool:
        pending = []
        for case in cases:
            if time.monotonic() - start > opts.seconds:
                break
            pending.append((case, pool.submit(run_case, opts, case.scene_name, *apply_mutations(case.seed, case.mutations, bounds))))
            while len(pending) >= opts.jobs or (pending and pending[0][1].done()):
                report(opts, tally, *pending.pop(0), bounds)
        for item in pending:
            report(opts, tally, *item, bounds)
    print(tally.line(f"seed {opts.seed}", time.monotonic() - start), flush=True)
    return tally


def report(opts, tally, case, future, bounds):
    outcome = future.result()
    tally.add(outcome)
    if opts.verbose:
        print(f"case {case.number}: {case.seed.name} {[m.describe() for m in case.mutations]}: {outcome.label()}"
              f" {outcome.note[:150]}")
    if outcome.failures:
        print(f"FAIL case {case.number} ({case.seed.name}; {', '.join(m.describe() for m in case.mutations)}): "
              f"{outcome.failures[0]}", flush=True)
        if opts.found:
            path = save_case(opts.found, case, *shrink(opts, case, outcome, bounds), outcome)
            print(f"  shrunk case: {path}", flush=True)


def replay(opts, corpus):
    """Every scene in `corpus` with the data files named after it; a '# fuzz: expect: <outcome>'
    line on top also pins the exit codes."""
    tally, start = Tally(), time.monotonic()
    names = sorted(os.listdir(corpus)) if os.path.isdir(corpus) else []
    for name in [n for n in names if n.endswith(".toml")]:
        stem, text = name[:-5], read_text(os.path.join(corpus, name))
        files = {f: read_text(os.path.join(corpus, f)) for f in names
                 if f.startswith((stem + ".", stem + "-")) and not f.endswith(".toml")}
        outcome = run_case(opts, name, text, files)
        expect = re.search(r"^# fuzz: expect: (.*)$", text, re.MULTILINE)
        if expect and expect.group(1).strip() != outcome.label():
            outcome.failures.append(f"outcome changed: expected {expect.group(1).strip()}, got {outcome.label()} "
                                    f"(update the '# fuzz: expect:' line if the change is intended)")
        tally.add(outcome)
        for f in outcome.failures:
            print(f"FAIL replay {name}: {f}", flush=True)
    print(tally.line(f"replay {corpus}", time.monotonic() - start), flush=True)
    return tally


def env_default(name, fallback, kind):
    value = os.environ.get(name)
    return kind(value) if value else fallback


def parse_args(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                epilog="QUENCH_FUZZ_SEED, QUENCH_FUZZ_CASES and QUENCH_FUZZ_SECONDS set the defaults "
                                       "of --seed, --cases and --seconds (so ctest can be asked for a longer run).")
    p.add_argument("quench", help="the quench program")
    p.add_argument("--problems", action="append", help="folder of seed scenes (repeatable; default: the "
                   "repository's problems/ and tests/fuzz/seeds/)")
    p.add_argument("--seed", type=int, default=env_default("QUENCH_FUZZ_SEED", 1, int))
    p.add_argument("--cases", type=int, default=env_default("QUENCH_FUZZ_CASES", 1500, int), help="at most this many cases")
    p.add_argument("--seconds", type=float, default=env_default("QUENCH_FUZZ_SECONDS", 150.0, float),
                   help="stop starting cases after this many seconds")
    p.add_argument("--replay", action="append", default=[], help="corpus folder whose every scene is run first "
                   "(repeatable; default: tests/fuzz/corpus/)")
    p.add_argument("--no-replay", action="store_true", help="skip the corpus")
    p.add_argument("--found", help="write each failing case, shrunk, to this folder")
    p.add_argument("--timeout", type=float, default=30.0, help="seconds per quench process before it counts as a hang")
    p.add_argument("--max-seconds", type=float, default=2.0, help="QUENCH_MAX_SECONDS for the runs (cost refusal)")
    p.add_argument("--jobs", type=int, default=1, help="cases run at once")
    p.add_argument("--shrink-runs", type=int, default=80, help="runs the shrinker may spend on one case")
    p.add_argument("--shrink-seconds", type=float, default=60.0, help="time the shrinker may spend on one case")
    p.add_argument("--run-uncosted", action="store_true", help="also run scenes with [optimize] or [pareto], "
                   "whose optimisation the cost estimate does not bound (they may run for minutes)")
    p.add_argument("--plots", action="store_true", help="let the runs draw their plots (gnuplot; slower)")
    p.add_argument("-v", "--verbose", action="store_true", help="one line per case")
    opts = p.parse_args(argv)
    opts.quench = os.path.abspath(opts.quench)
    opts.problems = opts.problems or [os.path.join(here, "..", "..", "problems"), os.path.join(here, "seeds")]
    if not opts.replay and not opts.no_replay:
        opts.replay = [os.path.join(here, "corpus")]
    return opts


def main(argv):
    opts = parse_args(argv)
    seeds = load_seeds(opts.problems)
    if not seeds:
        sys.exit(f"fuzz: no seed scenes in {', '.join(opts.problems)}")
    bounds = load_bounds(opts.quench)
    failures = 0
    for corpus in [] if opts.no_replay else opts.replay:
        failures += len(replay(opts, corpus).failures)
    if opts.cases > 0:
        failures += len(fuzz(opts, seeds, bounds).failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
