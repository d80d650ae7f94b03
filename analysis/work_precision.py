#!/usr/bin/python3
"""Work-precision harness: the same deterministic scene run with several
integrators, each compared with a tight reference run, and the work each took.

Usage (only /usr/bin/python3 has numpy and h5py here):

    /usr/bin/python3 analysis/work_precision.py SELM SCENE.yaml
        [--reference "imex ARK548L2SA rtol=1e-12 atol=1e-14"]
        [--config "imex ARK436L2SA step=0.05,0.025,0.0125"]
        [--config "cvode rtol=1e-4,1e-6,1e-8"] ...
        [--out DIR] [--csv FILE]

SELM is the selm binary, SCENE a scene file (docs/scene-format.md) at
temperature 0. A configuration is a string of words:

    METHOD [TABLE] [KEY=VALUE[,VALUE...]] ...

METHOD is imex, erk or cvode; TABLE (optional, also TABLE=...) an imex pair or an
ARKODE ERK table name; KEY one of step, rtol, atol, max_order, stability_check,
stage_solver (the integrator keys of docs/scene-format.md, written as the scene
takes them). A comma-separated list makes a sequence of runs: keys with lists are
taken in step (they must have the same length), single values apply to every run.
"imex ARK436L2SA step=0.05,0.025,0.0125" is three fixed-step runs;
"cvode rtol=1e-4,1e-6,1e-8" three adaptive ones. rtol without atol takes
atol = rtol * V, V the largest |w| component over the reference's snapshots (the
scene's velocity unit; atol is also the particles' absolute tolerance, in the
length unit: docs/scene-format.md); the atol used is printed. The reference must
be one run and must give atol if it gives rtol (default
"imex ARK548L2SA rtol=1e-12 atol=1e-14").

What it does. For each run the scene's top-level `integrator` section (block or
flow style) is replaced by a one-line flow mapping on the section's first line,
the rest of its lines left blank, so every other line keeps its number (selm's
messages then point at the original scene's lines). Nothing else is changed, with
two exceptions that do not change what is run: relative `file:`/`path:` values
in the `initial` and `structures` sections are made absolute (selm reads them
relative to the scene file's directory, and the generated scenes live in the
output directory), and a `sweep` section, which `selm run` ignores, is blanked
out as `selm sweep` does for its points (its parameter may name an integrator
key). Scenes the harness cannot compare are refused with a message (exit 2):
temperature > 0 (runs with noise are not deterministic: set temperature: 0
yourself; nothing is forced silently), regime: overdamped (no fluid), run.steps
(the run length would change with the step: give run.duration), and a missing or
duplicated top-level integrator section.

Every generated scene is checked first (selm check; an invalid configuration
stops everything before any run). Then the reference and each configuration are
run as `selm run SCENE -o OUT.h5 --force -q`, in DIR (--out, created if needed;
default a temporary directory, removed at the end). Scenes and outputs are named
by configuration, e.g. DIR/imex_ARK436L2SA_step0.05.{yaml,h5},
DIR/reference_imex_ARK548L2SA_rtol1e-12_atol1e-14.h5. OMP_NUM_THREADS is passed
on (set to 1 if unset): wall times are only comparable at one thread count.

What is measured (one row per run; stdout, and FILE with --csv):

  role, method, table          reference or run; the table as selm reports it
  step, rtol, atol             as given (atol as used)
  status                       ok, unstable (refused), strain per step (refused),
                               no embedding (refused), failed: ..., mismatch: ...
  steps, step_attempts, error_test_failures, rhs_explicit, rhs_implicit,
  linear_solves, wall_seconds  /run_statistics (docs/output-format.md); note that
                               erk and cvode count each whole right-hand side
                               once in both rhs_explicit and rhs_implicit
  fluid_error                  max |w - w_ref| / max |w_ref| over the last
                               snapshot of /fields/velocity (every node and
                               component, the lattice frame); both last snapshots
                               must be at the same time (to a relative 1e-9) and
                               lattice strain, otherwise the row is a mismatch
  particle_error               max |X - X_ref| over particles and components at
                               the last row of /particles/positions, in the
                               scene's length unit (unwrapped lab positions);
                               blank without structures
  order_fluid, order_particles for each fixed-step sequence, between each run and
                               the one before it in the list:
                               log(e_prev / e) / log(h_prev / h)
  note, output                 selm's reason for a refusal or failure; the file

An erk fixed step beyond the table's stability limit, which selm refuses (exit
2, "is unstable at this step"), is reported as "unstable (refused)" with the
largest stable step selm gives, and is not an error; so are a fixed step that
strains the lattice by more than 4 ("strain per step (refused)") and adaptive erk
on a table without an embedding ("no embedding (refused)"). The errors are against the
reference, so they mean something only well above the reference's own error
(check with a tighter reference) and observed orders only where both errors are
well above it; at large steps they are in the pre-asymptotic range.

Exit status: 0 when every run completed or was refused as above; 1 when a
run failed (exit 1 or 3 of selm) or could not be compared (the table is still
printed, and the message goes to stderr); 2 for a usage error, a scene the
harness refuses, or a configuration selm check rejects.
"""

import argparse
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

DEFAULT_REFERENCE = "imex ARK548L2SA rtol=1e-12 atol=1e-14"
METHODS = ("imex", "erk", "cvode")
KEYS = ("table", "step", "rtol", "atol", "max_order", "stability_check",
        "stage_solver")
NUMERIC_KEYS = ("step", "rtol", "atol")
TIME_RTOL = 1e-9
# selm's defaults (docs/scene-format.md); cvode's is replaced by what the output says
DEFAULT_TABLE = {"imex": "ARK324L2SA", "erk": "ARK324L2SA_ERK_4_2_3", "cvode": "BDF"}


class Refusal(Exception):
    """A problem with the inputs: message, exit 2."""


# --------------------------------------------------------------------------
# Scene text surgery (no YAML library: the scene is edited as text).

TOP_KEY = re.compile(r"^([A-Za-z_][A-Za-z0-9_-]*)[ \t]*:(?=[ \t]|$)")


def unquoted(line, start=0):
    """(index, char) of the characters of line from start that lie outside YAML
    quotes ('' inside single quotes, backslash escapes inside double quotes); a
    quote opens a scalar only at the start of the line or after a blank, {, [, ,
    or :."""
    quote = None
    i = start
    while i < len(line):
        c = line[i]
        if quote == "'":
            if c == "'":
                if i + 1 < len(line) and line[i + 1] == "'":
                    i += 1
                else:
                    quote = None
        elif quote == '"':
            if c == "\\":
                i += 1
            elif c == '"':
                quote = None
        elif c in "'\"" and (i == 0 or line[i - 1] in " \t{[,:"):
            quote = c
        else:
            yield i, c
        i += 1


def comment_start(line, start=0):
    """Index of a comment's '#' in line (outside quotes), or len(line)."""
    for i, c in unquoted(line, start):
        if c == "#" and (i == 0 or line[i - 1] in " \t"):
            return i
    return len(line)


def is_content(line):
    s = line.strip()
    return bool(s) and not s.startswith("#")


def top_level_keys(lines):
    """[(key, line index)] of the root mapping's keys (at column 0); the inside
    of a flow collection that spans lines is skipped."""
    keys = []
    i = 0
    while i < len(lines):
        line = lines[i]
        m = None
        if line and line[0] not in " \t#" and not line.startswith(("---", "...")):
            m = TOP_KEY.match(line)
        if m:
            keys.append((m.group(1), i))
            value = line[m.end():comment_start(line, m.end())].strip()
            if value.startswith(("{", "[")):
                end = flow_end(lines, i, line.index(value[0], m.end()))
                if end is not None:
                    i = end[0]
        i += 1
    return keys


def flow_end(lines, i, col):
    """(line, column) just past the flow collection opened at lines[i][col]."""
    depth = 0
    while i < len(lines):
        line = lines[i][:comment_start(lines[i], col)]
        for j, c in unquoted(line, col):
            if c in "{[":
                depth += 1
            elif c in "}]":
                depth -= 1
                if depth == 0:
                    return i, j + 1
        i += 1
        col = 0
    return None


def section_span(lines, key, scene):
    """The top-level section KEY: None if absent, else (first, last, end_col):
    its lines first..last (inclusive) and, for a flow value, the column just past
    its closing bracket on line last (None for block and scalar values)."""
    found = [i for k, i in top_level_keys(lines) if k == key]
    if not found:
        return None
    if len(found) > 1:
        raise Refusal(f"{scene}: the top-level key '{key}' appears more than once "
                      f"(lines {', '.join(str(i + 1) for i in found)})")
    first = found[0]
    line = lines[first]
    m = TOP_KEY.match(line)
    rest_at = m.end()
    stop = comment_start(line, rest_at)
    value = line[rest_at:stop].strip()
    if value[:1] in ("&", "*", "!", "|", ">"):
        raise Refusal(f"{scene}:{first + 1}: {key}: anchors, aliases, tags and block "
                      f"scalars are not supported by this harness")
    if value.startswith(("{", "[")):
        col = line.index(value[0], rest_at)
        end = flow_end(lines, first, col)
        if end is None:
            raise Refusal(f"{scene}:{first + 1}: {key}: unterminated flow collection")
        last, end_col = end
        tail = lines[last][end_col:]
        if tail.strip() and not tail.strip().startswith("#"):
            raise Refusal(f"{scene}:{last + 1}: {key}: unexpected text after the flow "
                          f"collection: {tail.strip()!r}")
        return first, last, end_col
    if value:
        return first, first, None
    last = first
    for j in range(first + 1, len(lines)):
        if not is_content(lines[j]):
            continue
        if lines[j][0] in " \t" or lines[j].startswith("- "):
            last = j
        else:
            break
    return first, last, None


def scalar_of(lines, key, scene):
    """The plain scalar value of a top-level key given on its own line, or None."""
    span = section_span(lines, key, scene)
    if span is None:
        return None
    line = lines[span[0]]
    m = TOP_KEY.match(line)
    return line[m.end():comment_start(line, m.end())].strip() or None


def section_text(lines, span):
    first, last, _ = span
    return "\n".join(l[:comment_start(l)] for l in lines[first:last + 1])


PATH_VALUE = re.compile(
    r"(?<![A-Za-z0-9_-])(file|path)([ \t]*:[ \t]+)"
    r"(\"(?:[^\"\\]|\\.)*\"|'(?:[^']|'')*'|[^\s,{}\[\]#'\"][^,{}\[\]#]*)")


def unquote(v):
    v = v.strip()
    if v.startswith('"'):
        return json.loads(v)
    if v.startswith("'"):
        return v[1:-1].replace("''", "'")
    return v


def absolutise_paths(lines, scene_dir, scene):
    """Make relative file:/path: values under initial and structures absolute."""
    for key in ("initial", "structures"):
        span = section_span(lines, key, scene)
        if span is None:
            continue
        for i in range(span[0], span[1] + 1):
            line = lines[i]
            cut = comment_start(line)
            head, tail = line[:cut], line[cut:]

            def fix(m):
                value = unquote(m.group(3))
                if os.path.isabs(value):
                    return m.group(0)
                full = os.path.normpath(os.path.join(scene_dir, value))
                return m.group(1) + m.group(2) + json.dumps(full)

            lines[i] = PATH_VALUE.sub(fix, head) + tail
    return lines


def blank_section(lines, key, scene):
    span = section_span(lines, key, scene)
    if span is not None:
        for i in range(span[0], span[1] + 1):
            lines[i] = ""
    return lines


class SceneTemplate:
    """The scene's text with its integrator section cut out, ready to take one."""

    def __init__(self, path):
        self.path = path
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise Refusal(f"{path}: cannot read the scene: {e.strerror}")
        self.trailing_newline = text.endswith("\n")
        lines = text.split("\n")
        if self.trailing_newline:
            lines.pop()
        if any(l.startswith("\t") for l in lines):
            raise Refusal(f"{path}: tabs in indentation are not YAML")
        keys = [k for k, _ in top_level_keys(lines)]
        if "integrator" not in keys:
            raise Refusal(f"{path}: no top-level 'integrator:' section at column 0 "
                          f"(the harness replaces it; a root written as a flow "
                          f"mapping is not supported)")
        regime = scalar_of(lines, "regime", path)
        if regime is not None and unquote(regime) == "overdamped":
            raise Refusal(f"{path}: regime: overdamped has no fluid to compare and "
                          f"takes only em/trapezoidal steps; this harness studies the "
                          f"fluctuating regime's integrators")
        temp = scalar_of(lines, "temperature", path)
        if temp is not None:
            try:
                t = float(temp)
            except ValueError:
                t = None          # selm check will say what is wrong with it
            if t is not None and t > 0:
                raise Refusal(
                    f"{path}: temperature is {temp}: runs with thermal noise are not "
                    f"deterministic and cannot be compared with a reference. The "
                    f"harness does not set temperature: 0 for you; write a copy of "
                    f"the scene with temperature: 0 (and no noise section) to study "
                    f"the deterministic integrators")
        span = section_span(lines, "integrator", path)
        self.original_step = None
        m = re.search(r"(?<![A-Za-z0-9_])step[ \t]*:[ \t]*([-+0-9.eE]+)",
                      section_text(lines, span))
        if m:
            self.original_step = m.group(1)
        run = section_span(lines, "run", path)
        if run is not None and re.search(r"(?<![A-Za-z0-9_])steps[ \t]*:",
                                         section_text(lines, run)):
            hint = ""
            ms = re.search(r"(?<![A-Za-z0-9_])steps[ \t]*:[ \t]*([0-9]+)",
                           section_text(lines, run))
            if ms and self.original_step:
                try:
                    hint = (f" (here duration: "
                            f"{int(ms.group(1)) * float(self.original_step):.12g})")
                except ValueError:
                    pass
            raise Refusal(f"{path}:{run[0] + 1}: run.steps ties the run's length to the "
                          f"step, so runs with other steps or tolerances would end at "
                          f"other times: give run.duration instead{hint}")
        first, last, end_col = span
        self.first = first
        self.nblank = last - first
        tail = ""
        if end_col is not None:
            tail = lines[last][end_col:]
        else:
            line = lines[first]
            tail = line[comment_start(line):]
            if tail:
                tail = " " + tail
        self.tail = tail
        lines = blank_section(lines, "sweep", path)
        lines = absolutise_paths(lines, os.path.dirname(os.path.abspath(path)), path)
        self.lines = lines

    def with_integrator(self, entries):
        body = ", ".join(f"{k}: {v}" for k, v in entries)
        out = list(self.lines)
        out[self.first:self.first + self.nblank + 1] = (
            [f"integrator: {{{body}}}{self.tail}"] + [""] * self.nblank)
        return "\n".join(out) + ("\n" if self.trailing_newline else "")


# --------------------------------------------------------------------------
# Configurations.

class Run:
    def __init__(self, role, method, values, seq=None):
        self.role = role            # "reference" or "run"
        self.method = method
        self.values = values        # ordered dict of integrator key -> text
        self.seq = seq              # index of the fixed-step sequence, or None
        self.status = ""
        self.note = ""
        self.stats = {}
        self.table_used = values.get("table", DEFAULT_TABLE[method])
        self.fluid_error = None
        self.particle_error = None
        self.order_fluid = None
        self.order_particles = None
        self.output = ""

    def entries(self):
        out = [("method", self.method)]
        for k in KEYS:
            if k in self.values:
                out.append((k, self.values[k]))
        return out

    def describe(self):
        return " ".join([self.method] + [f"{k}={v}" for k, v in self.values.items()])

    def name(self):
        parts = [self.method]
        if "table" in self.values:
            parts.append(self.values["table"])
        for k in KEYS[1:]:
            if k in self.values:
                parts.append(f"{k}{self.values[k]}")
        stem = "_".join(parts)
        if self.role == "reference":
            stem = "reference_" + stem
        return re.sub(r"[^A-Za-z0-9._+-]", "_", stem)


def parse_config(text, what):
    words = text.split()
    if not words:
        raise Refusal(f"{what}: empty configuration")
    method = words[0]
    if method not in METHODS:
        raise Refusal(f"{what} {text!r}: the method must be one of "
                      f"{', '.join(METHODS)} (got {method!r})")
    values = {}
    for w in words[1:]:
        if "=" in w:
            k, _, v = w.partition("=")
        elif "table" not in values:
            k, v = "table", w
        else:
            raise Refusal(f"{what} {text!r}: {w!r} is not KEY=VALUE (one table only)")
        if k not in KEYS:
            raise Refusal(f"{what} {text!r}: unknown key {k!r} "
                          f"(known: {', '.join(KEYS)})")
        if k in values:
            raise Refusal(f"{what} {text!r}: {k} given twice")
        items = [x for x in v.split(",")]
        if not items or any(not x for x in items):
            raise Refusal(f"{what} {text!r}: {k} has an empty value")
        if k in NUMERIC_KEYS:
            for x in items:
                try:
                    f = float(x)
                except ValueError:
                    raise Refusal(f"{what} {text!r}: {k}={x} is not a number")
                if not math.isfinite(f) or f <= 0:
                    raise Refusal(f"{what} {text!r}: {k}={x} must be positive")
        values[k] = items
    lengths = {len(v) for v in values.values() if len(v) > 1}
    if len(lengths) > 1:
        raise Refusal(f"{what} {text!r}: the lists have different lengths")
    n = lengths.pop() if lengths else 1
    if "step" in values and ("rtol" in values or "atol" in values):
        raise Refusal(f"{what} {text!r}: give either step or rtol (and atol)")
    if "step" not in values and "rtol" not in values:
        raise Refusal(f"{what} {text!r}: give step=... (fixed) or rtol=... (adaptive)")
    if "atol" in values and "rtol" not in values:
        raise Refusal(f"{what} {text!r}: atol without rtol")
    runs = []
    for i in range(n):
        runs.append((method, {k: (v[i] if len(v) > 1 else v[0])
                              for k, v in values.items()}))
    return runs


# --------------------------------------------------------------------------
# Running selm.

def selm_env():
    env = dict(os.environ)
    env.setdefault("OMP_NUM_THREADS", "1")
    return env


def last_message(stderr):
    lines = [l for l in stderr.strip().splitlines() if l.strip()]
    return lines[-1].strip() if lines else "(no message)"


UNSTABLE = re.compile(r"is unstable at this step")
STABLE_STEP = re.compile(r"use step <= ([0-9.eE+-]+)")
# steps selm refuses for what they are, reported as rows like an unstable step
STEP_REFUSALS = ((re.compile(r"the strain per step, .* exceeds"), "strain per step"),
                 (re.compile(r"has no embedded method"), "no embedding"))


def classify_refusal(rc, stderr):
    """(status, note) of a refusal reported as a row (a step the integrator cannot
    take: unstable, too much strain per step, adaptive without an embedding), or
    None."""
    if rc != 2:
        return None
    if UNSTABLE.search(stderr):
        m = STABLE_STEP.search(stderr)
        return "unstable (refused)", (f"largest stable step {m.group(1)}" if m else
                                      last_message(stderr))
    for pattern, what in STEP_REFUSALS:
        if pattern.search(stderr):
            return f"{what} (refused)", last_message(stderr)
    return None


def write_scene(template, run, outdir, used):
    stem = run.name()
    base, k = stem, 2
    while stem in used:
        stem = f"{base}-{k}"
        k += 1
    used.add(stem)
    scene = os.path.join(outdir, stem + ".yaml")
    with open(scene, "w", encoding="utf-8") as f:
        f.write(template.with_integrator(run.entries()))
    run.scene = scene
    run.source = template.path
    run.output = os.path.join(outdir, stem + ".h5")


def check(selm, run, outdir):
    p = subprocess.run([selm, "check", run.scene], cwd=outdir, env=selm_env(),
                       capture_output=True, text=True)
    if p.returncode == 0:
        return True
    refused = classify_refusal(p.returncode, p.stderr)
    if refused is not None:
        run.status, run.note = refused
        return False
    raise Refusal(f"selm check rejects the {run.role} configuration "
                  f"\"{run.describe()}\" (exit {p.returncode}; the scene "
                  f"{run.scene} is {run.source} with its integrator section "
                  f"replaced, line numbers kept):\n{p.stderr.strip()}")


def execute(selm, run, outdir):
    """Run it; True if it completed."""
    p = subprocess.run([selm, "run", run.scene, "-o", run.output, "--force", "-q"],
                       cwd=outdir, env=selm_env(), capture_output=True, text=True)
    if p.returncode == 130:
        raise KeyboardInterrupt
    if p.returncode == 0:
        run.status = "ok"
        if p.stderr.strip():
            run.note = last_message(p.stderr)      # warnings (e.g. bond reach)
        return True
    refused = classify_refusal(p.returncode, p.stderr)
    if refused is not None:
        run.status, run.note = refused
        return False
    run.status = f"failed (exit {p.returncode})"
    run.note = last_message(p.stderr)
    return False


def as_py(v):
    return v.item() if hasattr(v, "item") else v


def read_output(run):
    with h5py.File(run.output, "r") as f:
        status = f.attrs.get("status", b"")
        status = status.decode() if isinstance(status, bytes) else str(status)
        if status != "completed":
            raise RuntimeError(f"{run.output}: status {status!r}")
        run.stats = {k: as_py(v) for k, v in f["run_statistics"].attrs.items()}
        method = f["integrator"].attrs.get("method", b"")
        method = method.decode() if isinstance(method, bytes) else str(method)
        run.method_text = method
        if run.method == "cvode" and method:
            run.table_used = method.replace("CVODE ", "")
        fields = f["fields"]
        if fields["velocity"].shape[0] == 0:
            raise RuntimeError(f"{run.output}: no velocity snapshot")
        run.t_last = float(fields["t"][-1])
        run.s_last = float(fields["strain_lattice"][-1])
        run.w_last = fields["velocity"][-1]
        run.vmax = 0.0
        if run.role == "reference":
            for i in range(fields["velocity"].shape[0]):
                run.vmax = max(run.vmax, float(np.abs(fields["velocity"][i]).max()))
        run.X_last = None
        if "particles" in f and "positions" in f["particles"]:
            pos = f["particles/positions"]
            if pos.shape[0] and pos.shape[1]:
                run.X_last = pos[-1]
                run.tX_last = float(f["timeseries/t"][pos.shape[0] - 1])


def compare(run, ref):
    """Set the errors; a mismatch note if the two cannot be compared."""
    tol = TIME_RTOL * max(abs(ref.t_last), 1e-300)
    if abs(run.t_last - ref.t_last) > tol:
        return (f"last snapshot at t = {run.t_last:.15g}, the reference's at "
                f"t = {ref.t_last:.15g}")
    if abs(run.s_last - ref.s_last) > 1e-9:
        return (f"last snapshot at lattice strain {run.s_last:.15g}, the "
                f"reference's at {ref.s_last:.15g}")
    if run.w_last.shape != ref.w_last.shape:
        return f"velocity shape {run.w_last.shape} against {ref.w_last.shape}"
    scale = float(np.abs(ref.w_last).max())
    diff = float(np.abs(run.w_last - ref.w_last).max())
    run.fluid_error = diff / scale if scale > 0 else (0.0 if diff == 0 else math.inf)
    if (run.X_last is None) != (ref.X_last is None):
        return "one output has particles, the other none"
    if ref.X_last is not None:
        if abs(run.tX_last - ref.tX_last) > tol:
            return (f"last particle row at t = {run.tX_last:.15g}, the reference's "
                    f"at t = {ref.tX_last:.15g}")
        if run.X_last.shape != ref.X_last.shape:
            return f"positions shape {run.X_last.shape} against {ref.X_last.shape}"
        run.particle_error = float(np.abs(run.X_last - ref.X_last).max())
    return None


def observed_orders(runs):
    seqs = {}
    for r in runs:
        if r.seq is not None:
            seqs.setdefault(r.seq, []).append(r)
    for seq in seqs.values():
        for prev, cur in zip(seq, seq[1:]):
            hp, hc = float(prev.values["step"]), float(cur.values["step"])
            if hp == hc:
                continue
            for attr, out in (("fluid_error", "order_fluid"),
                              ("particle_error", "order_particles")):
                ep, ec = getattr(prev, attr), getattr(cur, attr)
                if ep and ec and ep > 0 and ec > 0 and math.isfinite(ep * ec):
                    setattr(cur, out, math.log(ep / ec) / math.log(hp / hc))


# --------------------------------------------------------------------------
# Report.

COLUMNS = ["role", "method", "table", "step", "rtol", "atol", "status", "steps",
           "step_attempts", "error_test_failures", "rhs_explicit", "rhs_implicit",
           "linear_solves", "wall_seconds", "fluid_error", "particle_error",
           "order_fluid", "order_particles", "note", "output"]
STAT_COLUMNS = ["steps", "step_attempts", "error_test_failures", "rhs_explicit",
                "rhs_implicit", "linear_solves", "wall_seconds"]


def row_of(r, fmt):
    row = {"role": r.role, "method": r.method, "table": r.table_used,
           "step": r.values.get("step", ""), "rtol": r.values.get("rtol", ""),
           "atol": r.values.get("atol", ""), "status": r.status, "note": r.note,
           "output": os.path.basename(r.output) if r.status == "ok" else ""}
    for k in STAT_COLUMNS:
        v = r.stats.get(k, "")
        if k == "wall_seconds" and v != "":
            v = fmt["wall"] % v
        row[k] = v
    for k, f in (("fluid_error", "err"), ("particle_error", "err"),
                 ("order_fluid", "order"), ("order_particles", "order")):
        v = getattr(r, k)
        row[k] = "" if v is None else fmt[f] % v
    return row


def print_table(runs, out):
    fmt = {"wall": "%.4f", "err": "%.3e", "order": "%.2f"}
    rows = [row_of(r, fmt) for r in runs]
    cols = [c for c in COLUMNS if c not in ("note", "output")]
    width = {c: max(len(c), *(len(str(r[c])) for r in rows)) for c in cols}
    print("  ".join(c.ljust(width[c]) for c in cols), file=out)
    for r in rows:
        print("  ".join(str(r[c]).ljust(width[c]) for c in cols).rstrip(), file=out)
    notes = [(i, r) for i, r in enumerate(rows) if r["note"]]
    for i, r in notes:
        print(f"  row {i + 1} ({r['method']} {r['table']} "
              f"{r['step'] or 'rtol=' + str(r['rtol'])}): {r['note']}", file=out)


def write_csv(runs, path):
    fmt = {"wall": "%.6g", "err": "%.10g", "order": "%.6g"}
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in runs:
            w.writerow(row_of(r, fmt))


def main(argv):
    ap = argparse.ArgumentParser(
        description="Work-precision study of selm's integrators on one scene "
                    "(see the top of this file).")
    ap.add_argument("selm", help="the selm binary")
    ap.add_argument("scene", help="the scene (temperature 0)")
    ap.add_argument("--reference", default=DEFAULT_REFERENCE,
                    help=f'the reference run (default "{DEFAULT_REFERENCE}")')
    ap.add_argument("--config", action="append", default=[],
                    help='a configuration, e.g. "imex ARK436L2SA step=0.05,0.025" '
                         '(repeatable)')
    ap.add_argument("--out", help="directory for the scenes and outputs "
                                  "(default: a temporary directory, removed at the end)")
    ap.add_argument("--csv", help="also write the table to this CSV file")
    args = ap.parse_args(argv)

    try:
        if not os.access(args.selm, os.X_OK):
            raise Refusal(f"{args.selm}: not an executable")
        if not args.config:
            raise Refusal("no --config given: nothing to compare with the reference")
        template = SceneTemplate(args.scene)
        refs = parse_config(args.reference, "--reference")
        if len(refs) != 1:
            raise Refusal("--reference must be one run (no lists)")
        if "rtol" in refs[0][1] and "atol" not in refs[0][1]:
            raise Refusal("--reference: give atol with rtol (the reference's atol "
                          "cannot be derived from a reference)")
        ref = Run("reference", *refs[0])
        runs = []
        for i, text in enumerate(args.config):
            group = parse_config(text, "--config")
            fixed = "step" in group[0][1]
            for method, values in group:
                runs.append(Run("run", method, values, seq=i if fixed else None))
    except Refusal as e:
        print(f"work_precision: {e}", file=sys.stderr)
        return 2

    selm = os.path.abspath(args.selm)
    tmp = None
    if args.out:
        outdir = os.path.abspath(args.out)
        os.makedirs(outdir, exist_ok=True)
    else:
        tmp = outdir = tempfile.mkdtemp(prefix="work_precision.")
    try:
        return study(selm, template, ref, runs, outdir, args)
    except Refusal as e:
        print(f"work_precision: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("work_precision: interrupted", file=sys.stderr)
        return 130
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)


def study(selm, template, ref, runs, outdir, args):
    used = set()
    # derived atol needs the reference's velocity scale: write those scenes later
    write_scene(template, ref, outdir, used)
    if not check(selm, ref, outdir):
        raise Refusal(f"the reference is refused ({ref.status}): {ref.note}")
    pending = [r for r in runs if "rtol" in r.values and "atol" not in r.values]
    for r in runs:
        if r not in pending:
            write_scene(template, r, outdir, used)
            check(selm, r, outdir)

    if not execute(selm, ref, outdir):
        raise Refusal(f"the reference run {ref.status}: {ref.note}")
    read_output(ref)
    final = float(np.abs(ref.w_last).max())
    if "atol" in ref.values and final > 0:
        floor = float(ref.values["atol"]) / final
        if floor > 1e-9:
            print(f"work_precision: warning: the reference's atol is {floor:.1e} of the "
                  f"largest |w| of its last snapshot ({final:.3g}): the reference may be "
                  f"that far off, and errors near it mean nothing (lower its atol)",
                  file=sys.stderr)
    if final < 1e-3 * ref.vmax:
        print(f"work_precision: warning: the field decays from {ref.vmax:.3g} to "
              f"{final:.3g} (largest |w|) by the last snapshot, against which the errors "
              f"are relative: absolute tolerances set against the early field (atol) "
              f"are then large errors at the end", file=sys.stderr)
    if pending:
        if ref.vmax <= 0:
            raise Refusal("the reference's velocity is zero everywhere: give atol")
        for r in pending:
            r.values["atol"] = "%.3g" % (float(r.values["rtol"]) * ref.vmax)
            write_scene(template, r, outdir, used)
            check(selm, r, outdir)
        print(f"work_precision: atol = rtol * {ref.vmax:.6g} (the reference's largest "
              f"|w|) where no atol was given")

    bad = 0
    for r in runs:
        if r.status.endswith("(refused)"):
            continue
        if not execute(selm, r, outdir):
            if r.status.startswith("failed"):
                bad += 1
                print(f"work_precision: \"{r.describe()}\": {r.status}: {r.note}",
                      file=sys.stderr)
            continue
        try:
            read_output(r)
            why = compare(r, ref)
        except (OSError, KeyError, RuntimeError) as e:
            why = str(e)
        if why:
            r.status, r.note = "mismatch", why
            r.fluid_error = r.particle_error = None
            bad += 1
            print(f"work_precision: {os.path.basename(r.output)}: cannot be compared "
                  f"with the reference: {why}", file=sys.stderr)
    observed_orders(runs)

    every = [ref] + runs
    print(f"work_precision: {args.scene}, outputs in {outdir}"
          + (" (temporary)" if not args.out else ""))
    print_table(every, sys.stdout)
    if args.csv:
        write_csv(every, args.csv)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
