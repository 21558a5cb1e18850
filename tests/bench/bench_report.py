#!/usr/bin/env python3
"""Helpers of scripts/bench: the machine record, whole-process timing, and the markdown
section of docs/benchmarks.md rendered from the run's JSON (no figure is typed by hand).

  bench_report.py machine OUT/machine.json --build-dir DIR --phase start|end
  bench_report.py process OUT/open_loop.json --repeats R --run-dir DIR -- COMMAND...
  bench_report.py render OUT DOC [--command TEXT]
"""
import argparse
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys
import time

BEGIN = "<!-- BEGIN scripts/bench -->"
END = "<!-- END scripts/bench -->"

# The goals of issue #10 (targets, not measurements).
GOAL_NS_PER_DOF_ITERATION = 100.0
GOAL_SCALING_RATIO = 11.0
GOAL_BYTES_PER_DOF = 600.0
GOAL_OPEN_LOOP_PROCESS_S = 0.050
GOAL_OPEN_LOOP_STEPPING_S = 0.002
GOAL_THREAD_SPEEDUP = 1.6


def fail(message):
    print("bench_report: " + message, file=sys.stderr)
    sys.exit(1)


def load_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        fail(f"{path}: {e}")


# --- machine ---------------------------------------------------------------------------------------

def first_line(command):
    try:
        return subprocess.run(command, capture_output=True, text=True, check=True).stdout.splitlines()[0].strip()
    except (OSError, subprocess.CalledProcessError, IndexError):
        return ""


def cmake_cache(build_dir, key):
    try:
        with open(os.path.join(build_dir, "CMakeCache.txt"), encoding="utf-8") as f:
            for line in f:
                if line.startswith(key + ":"):
                    return line.split("=", 1)[1].strip()
    except OSError:
        pass
    return ""


def cpu_model():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def os_name():
    try:
        with open("/etc/os-release", encoding="utf-8") as f:
            for line in f:
                if line.startswith("PRETTY_NAME="):
                    return line.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    return platform.system()


def machine(args):
    record = load_json(args.file) if args.phase == "end" and os.path.exists(args.file) else {}
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    record[f"date_{args.phase}"] = now
    record[f"load_average_{args.phase}"] = list(os.getloadavg())
    if args.phase == "start":
        compiler = cmake_cache(args.build_dir, "CMAKE_CXX_COMPILER")
        record.update({
            "cpu_model": cpu_model(),
            "cpus": os.cpu_count(),
            "memory_bytes": os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"),
            "os": os_name(),
            "kernel": platform.release(),
            "compiler": first_line([compiler, "--version"]) if compiler else "",
            "build_type": cmake_cache(args.build_dir, "CMAKE_BUILD_TYPE"),
            "git_commit": first_line(["git", "rev-parse", "--short", "HEAD"]),
            "git_dirty": bool(subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"],
                                             capture_output=True, text=True).stdout.strip()),
        })
    with open(args.file, "w", encoding="utf-8") as f:
        json.dump(record, f, indent=2)
        f.write("\n")


# --- whole-process timing --------------------------------------------------------------------------

def process(args):
    if not args.process_command:
        fail("process: no command after --")
    walls, stepping, in_process = [], [], []
    for _ in range(args.repeats):
        start = time.perf_counter()
        r = subprocess.run(args.process_command, capture_output=True, text=True)
        walls.append(time.perf_counter() - start)
        if r.returncode != 0:
            fail(f"{' '.join(args.process_command)}: exit code {r.returncode}: {r.stderr.strip()}")
        run = load_json(os.path.join(args.run_dir, "run.json"))
        stepping.append(run["stepping_seconds"])
        in_process.append(run["wall_seconds"])
    with open(args.file, "w", encoding="utf-8") as f:
        json.dump({"command": args.process_command, "repeats": args.repeats, "process_seconds": walls,
                   "stepping_seconds": stepping, "run_job_seconds": in_process,
                   "steps": run["steps"], "newton_iterations": run["newton_iterations"],
                   "equations": run["equations"], "linear_solver": run["linear_solver"]}, f, indent=2)
        f.write("\n")


# --- rendering -------------------------------------------------------------------------------------

def fmt(x, digits=3):
    """A number with `digits` significant digits, no exponent for everyday sizes."""
    if x is None:
        return "—"
    if x == 0:
        return "0"
    magnitude = abs(x)
    if 1e-3 <= magnitude < 1e7:
        decimals = max(0, digits - 1 - int(f"{magnitude:e}".split("e")[1]))
        return f"{x:,.{decimals}f}".replace(",", " ")
    return f"{x:.{digits - 1}e}"


def power_of_ten(n):
    e = len(str(n)) - 1
    return f"10^{e}" if n == 10 ** e and e > 1 else str(n)


def met(ok):
    return "**met**" if ok else "**missed**"


def is_default_run(entry):
    """bench newton with the default solver and no run.threads override."""
    return entry.get("solver") == "auto" and not any(o.startswith("run.threads=") for o in entry.get("overrides", [])) \
        and "skipped" not in entry and "threads_requested" not in entry


def threads_override(entry):
    for o in entry.get("overrides", []):
        if o.startswith("run.threads="):
            return o.split("=", 1)[1]
    return None


def per_step(entry):
    """Stepping wall time a step, without the integrator's start (the one initial acceleration)."""
    return (entry["seconds_stepping"] - entry.get("seconds_start", 0.0)) / entry["steps"]


def cpu_note(entry):
    return f" (CPU: {fmt(entry['cpu_ns_per_dof_iteration'])})" if "cpu_ns_per_dof_iteration" in entry else ""


class Report:
    def __init__(self, out):
        self.machine = load_json(os.path.join(out, "machine.json"))
        self.kernels = load_json(os.path.join(out, "kernels.json"))
        self.newton = load_json(os.path.join(out, "newton.json"))
        self.open_loop = load_json(os.path.join(out, "open_loop.json"))
        self.bench = {b["name"]: b for b in self.kernels.get("benchmarks", []) if b.get("run_type", "iteration") == "iteration"}
        self.default = {e["elements"]: e for e in self.newton if is_default_run(e)}

    # Kernel time in seconds (CPU time, the work of the one thread; see the doc's notes).
    def seconds(self, name):
        b = self.bench.get(name)
        if b is None or b.get("error_occurred"):
            return None
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
        return b["cpu_time"] * scale

    def triad_bandwidth(self):
        large = [b for n, b in self.bench.items() if n.startswith("BM_StreamTriad/") and int(n.split("/")[1]) > 1 << 20]
        return large[0]["bytes_per_second"] if large else None

    def kernel_sizes(self):
        return sorted({int(n.split("/")[-1]) for n in self.bench if n.startswith("BM_SystemEvaluate/")})

    def solvers(self):
        names = []
        for n in self.bench:
            if n.startswith("BM_Factorize/"):
                s = n.split("/")[1]
                if s not in names:
                    names.append(s)
        return names

    # --- sections ---

    def header(self, command):
        m = self.machine
        la0 = ", ".join(f"{x:.2f}" for x in m.get("load_average_start", []))
        la1 = ", ".join(f"{x:.2f}" for x in m.get("load_average_end", []))
        lines = [
            f"Generated by `{command}` from the JSON it wrote (machine.json, kernels.json, newton.json, "
            "open_loop.json); do not edit by hand.",
            "",
            f"- **Date**: {m.get('date_start', '?')} to {m.get('date_end', '?')}",
            f"- **Machine**: {m.get('cpu_model', '?')}, {m.get('cpus', '?')} CPUs, "
            f"{fmt(m.get('memory_bytes', 0) / 2 ** 30)} GiB; {m.get('os', '?')}, Linux {m.get('kernel', '?')}",
            f"- **Build**: {m.get('build_type', '?')}, {m.get('compiler', '?')}; commit {m.get('git_commit', '?')}"
            + (" with uncommitted changes" if m.get("git_dirty") else ""),
            f"- **Load average** (1, 5, 15 min): {la0} at the start, {la1} at the end",
        ]
        return lines

    def goals(self):
        rows = []
        largest = max(self.default) if self.default else None

        def ns_goal(n):
            e = self.default.get(n)
            if e is None:
                return [f"ns per DOF and Newton iteration at N = {power_of_ten(n)}", f"≤ {fmt(GOAL_NS_PER_DOF_ITERATION)}",
                        "not measured", f"— (largest N run: {power_of_ten(largest) if largest else 'none'})"]
            x = e["ns_per_dof_iteration"]
            return [f"ns per DOF and Newton iteration at N = {power_of_ten(n)} (stepping wall time)",
                    f"≤ {fmt(GOAL_NS_PER_DOF_ITERATION)}", fmt(x) + cpu_note(e), met(x <= GOAL_NS_PER_DOF_ITERATION)]
        rows.append(ns_goal(10 ** 5))
        rows.append(ns_goal(10 ** 6))
        a, b = self.default.get(10 ** 5), self.default.get(10 ** 6)
        if a and b:
            ratio = per_step(b) / per_step(a)
            rows.append(["t(10^6) / t(10^5), stepping wall time a step (less the start)", f"≤ {fmt(GOAL_SCALING_RATIO)}",
                         f"{fmt(ratio)} ({fmt(per_step(b))} s / {fmt(per_step(a))} s)", met(ratio <= GOAL_SCALING_RATIO)])
        else:
            rows.append(["t(10^6) / t(10^5), stepping wall time a step (less the start)", f"≤ {fmt(GOAL_SCALING_RATIO)}", "not measured", "—"])
        if b:
            x = b["bytes_per_dof"]
            rows.append(["peak memory per DOF at N = 10^6 (peak RSS / DOFs)", f"≤ {fmt(GOAL_BYTES_PER_DOF)} B",
                         f"{fmt(x)} B ({fmt(b['peak_rss_bytes'] / 2 ** 30)} GiB)", met(x <= GOAL_BYTES_PER_DOF)])
        else:
            rows.append(["peak memory per DOF at N = 10^6", f"≤ {fmt(GOAL_BYTES_PER_DOF)} B", "not measured", "—"])
        o = self.open_loop
        p_min, p_med = min(o["process_seconds"]), statistics.median(o["process_seconds"])
        s_min, s_med = min(o["stepping_seconds"]), statistics.median(o["stepping_seconds"])
        rows.append([f"open loop, whole process (min, median of {o['repeats']})", f"< {fmt(GOAL_OPEN_LOOP_PROCESS_S * 1e3)} ms",
                     f"{fmt(p_min * 1e3)} ms, {fmt(p_med * 1e3)} ms", met(p_med < GOAL_OPEN_LOOP_PROCESS_S)])
        rows.append([f"open loop, stepping (min, median of {o['repeats']})", f"< {fmt(GOAL_OPEN_LOOP_STEPPING_S * 1e3)} ms",
                     f"{fmt(s_min * 1e3)} ms, {fmt(s_med * 1e3)} ms", met(s_med < GOAL_OPEN_LOOP_STEPPING_S)])
        rows.append(self.thread_goal())
        rows.append(self.stepping_speedup())
        return ["| goal | target | measured | |", "|---|---|---|---|"] + ["| " + " | ".join(r) + " |" for r in rows]

    def thread_goal(self):
        """The goal: element evaluation and assembly (System::evaluate) at 10^6 on 1 and 2
        threads, from the kernel BM_SystemEvaluateSpeedup (1 and 2 threads in turn on one
        System), else from the BM_SystemEvaluateThreads pair."""
        label = "speed-up of element evaluation and assembly from 1 to 2 threads at N = 10^6"
        def kernel(prefix):  # the name carries the kernel's options (min_time, real_time)
            return next((b for name, b in self.bench.items() if name.startswith(prefix)), None)
        paired = [b for b in self.kernels.get("benchmarks", [])
                  if b.get("run_type", "iteration") == "iteration" and b["name"].startswith("BM_SystemEvaluateSpeedup/1000000/")
                  and "speedup" in b]
        if paired:
            def median(key):
                return statistics.median(b[key] for b in paired)
            def spread(key):
                return f"{fmt(min(b[key] for b in paired))}–{fmt(max(b[key] for b in paired))}"
            s = median("speedup")
            return [label, f"≥ {fmt(GOAL_THREAD_SPEEDUP)}",
                    f"{fmt(s)}× (median of {len(paired)} runs, {spread('speedup')}; {fmt(median('ms_1_thread'))} → "
                    f"{fmt(median('ms_2_threads'))} ms, 1 and 2 threads in turn on one System); the machine's own "
                    f"2-thread speed-up on pure arithmetic in the same runs: {fmt(median('arithmetic_speedup'))}× "
                    f"({spread('arithmetic_speedup')})",
                    met(s >= GOAL_THREAD_SPEEDUP)]
        one, two = kernel("BM_SystemEvaluateThreads/1000000/1/"), kernel("BM_SystemEvaluateThreads/1000000/2/")
        if one and two:
            s = one["real_time"] / two["real_time"]
            return [label, f"≥ {fmt(GOAL_THREAD_SPEEDUP)}",
                    f"{fmt(s)}× ({fmt(one['real_time'])} → {fmt(two['real_time'])} {one['time_unit']})",
                    met(s >= GOAL_THREAD_SPEEDUP)]
        return [label, f"≥ {fmt(GOAL_THREAD_SPEEDUP)}×", "not measured (kernel not run)", "—"]

    def stepping_speedup(self):
        """Not a goal: the whole stepping on 1 and 2 threads at 10^6 (the factorization and
        solve stay on one thread)."""
        label = "speed-up of the whole stepping from 1 to 2 threads at N = 10^6 (not a goal)"
        by = {threads_override(e): e for e in self.newton
              if e.get("elements") == 10 ** 6 and threads_override(e) and "skipped" not in e}
        if "1" in by and "2" in by:
            s = per_step(by["1"]) / per_step(by["2"])
            return [label, "—", f"{fmt(s)}× a step", "—"]
        return [label, "—", "not measured", "—"]

    def newton_table(self):
        lines = ["| N | DOFs | solver | threads | steps | Newton it. | stepping s | start s | s a step | ns / (DOF·it.) "
                 "| CPU ns / (DOF·it.) | setup s | peak RSS MiB | B / DOF |",
                 "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for e in self.newton:
            n = power_of_ten(e["elements"])
            if "skipped" in e:
                t = e.get("threads_requested") or ""
                lines.append(f"| {n} | — | {e['solver']} | {t or '—'} | — | — | {e['skipped']} | | | | | | | |")
                continue
            solver = e["solver"] if e["solver"] == e["solver_used"] else f"{e['solver']} → {e['solver_used']}"
            status = "" if e.get("completed") else f" (stopped: {e.get('message', '')})"
            lines.append(f"| {n} | {e['dofs']} | {solver} | {e['threads']} | {e['steps']}{status} | {e['newton_iterations']} "
                         f"| {fmt(e['seconds_stepping'])} | {fmt(e.get('seconds_start'))} | {fmt(per_step(e))} "
                         f"| {fmt(e['ns_per_dof_iteration'])} | {fmt(e.get('cpu_ns_per_dof_iteration'))} "
                         f"| {fmt(e['seconds_setup'])} | {fmt(e['peak_rss_bytes'] / 2 ** 20)} | {fmt(e['bytes_per_dof'])} |")
        return lines

    def memory(self):
        """Where the memory goes at the largest N of the default runs (when the JSON says)."""
        if not self.default:
            return []
        e = self.default[max(self.default)]
        if "rss_after_system_bytes" not in e:
            return []
        mib = lambda key: fmt(e[key] / 2 ** 20)
        per = lambda key: fmt(e[key] / e["dofs"])
        return ["", f"Resident memory of the default run at N = {power_of_ten(e['elements'])} ({e['dofs']} DOFs): "
                f"{mib('baseline_rss_bytes')} MiB at the start, {mib('rss_after_scenario_bytes')} MiB "
                f"({per('rss_after_scenario_bytes')} B/DOF) once the scenario (model, elements) is built, "
                f"{mib('rss_after_system_bytes')} MiB ({per('rss_after_system_bytes')} B/DOF) once the System "
                f"(pattern, matrices) is, {mib('peak_rss_bytes')} MiB ({per('peak_rss_bytes')} B/DOF) at the peak "
                "(factorizations, transients)."]

    def solver_table(self, kind, title):
        solvers = self.solvers()
        lines = [f"| N | DOFs | " + " | ".join(solvers) + " |", "|---|---|" + "---|" * len(solvers)]
        dense_max = self.kernels.get("context", {}).get("dense_max_dofs", "?")
        for n in self.kernel_sizes():
            dofs = self.bench[f"BM_SystemEvaluate/{n}"]["dofs"]
            cells = []
            for s in solvers:
                t = self.seconds(f"BM_{kind}/{s}/{n}")
                if t is None:
                    cells.append(f"not run (> {dense_max} DOFs)" if s == "dense" else "—")
                else:
                    cells.append(fmt(t * 1e6))
            lines.append(f"| {power_of_ten(n)} | {int(dofs)} | " + " | ".join(cells) + " |")
        return [f"{title} (µs a call):", ""] + lines

    def controlled_table(self):
        """Factorization + solve on the controlled beam's matrix: KLU against the banded LU with a
        border (BM_FactorSolveControlled)."""
        sizes = sorted({int(n.split("/")[-1]) for n in self.bench if n.startswith("BM_FactorSolveControlled/klu/")})
        if not sizes:
            return ["(the controlled-beam kernels were not run)"]
        lines = ["| N | DOFs | klu µs | banded µs (border equations) | klu / banded |", "|---|---|---|---|---|"]
        for n in sizes:
            klu, banded = self.seconds(f"BM_FactorSolveControlled/klu/{n}"), self.seconds(f"BM_FactorSolveControlled/banded/{n}")
            b = self.bench.get(f"BM_FactorSolveControlled/banded/{n}", {})
            dofs = self.bench[f"BM_FactorSolveControlled/klu/{n}"]["dofs"]
            ratio = fmt(klu / banded) if klu and banded else "—"
            lines.append(f"| {power_of_ten(n)} | {int(dofs)} | {fmt(klu * 1e6) if klu else '—'} | "
                         f"{fmt(banded * 1e6) if banded else '—'} ({int(b.get('border', 0))}) | {ratio} |")
        return ["A Newton iteration's factorization and solve on the controlled beam's matrix (hinged, the "
                "slewing note's shadow-beam controller sensing the tip: a band and the root rotation's row "
                "reaching the tip), CPU µs a call:", ""] + lines

    def auto_picks(self):
        picks = {}
        for e in self.newton:
            if e.get("solver") == "auto" and "solver_used" in e:
                picks.setdefault(e["solver_used"], []).append(power_of_ten(e["elements"]))
        return "; ".join(f"{s} at N = {', '.join(dict.fromkeys(ns))}" for s, ns in picks.items()) or "not run"

    def stream(self):
        lines = ["| kernel | array | GB/s |", "|---|---|---|"]
        for name, b in self.bench.items():
            if name.startswith("BM_Stream"):
                n = int(name.split("/")[1])
                lines.append(f"| {name.split('/')[0][9:].lower()} | {n} doubles ({fmt(8 * n / 2 ** 20)} MiB) "
                             f"| {fmt(b['bytes_per_second'] / 1e9)} |")
        return lines

    def bandwidth_table(self):
        bw = self.triad_bandwidth()
        sizes = self.kernel_sizes()
        if bw is None or not sizes:
            return ["(no stream triad or beam kernel in this run)"]
        n = sizes[-1]
        elements, evaluate = self.seconds(f"BM_ElementsAll/{n}"), self.seconds(f"BM_SystemEvaluate/{n}")
        b_el = self.bench[f"BM_ElementsAll/{n}"]["bytes"]
        b_ev = self.bench[f"BM_SystemEvaluate/{n}"]["bytes"]
        parts = [("element evaluation (every element, force and tangent)", elements, b_el),
                 ("scatter (System::evaluate less the element evaluation)",
                  evaluate - elements if evaluate is not None and elements is not None else None, b_ev),
                 ("assembly, whole (System::evaluate with the matrix, compressed: klu)", evaluate, b_ev)]
        band = f"BM_SystemEvaluateBand/{n}"
        if band in self.bench:
            parts.append(("assembly into the band (System::evaluate, band assembly: the default for a beam)",
                          self.seconds(band), self.bench[band]["bytes"]))
        for kind, label in (("Factorize", "factorization"), ("Solve", "solve")):
            name = f"BM_{kind}/auto/{n}"
            if name in self.bench:
                parts.append((f"{label} (auto: the default)", self.seconds(name), self.bench[name]["bytes"]))
        lines = [f"N = {power_of_ten(n)} ({int(self.bench[f'BM_SystemEvaluate/{n}']['dofs'])} DOFs), bandwidth "
                 f"{fmt(bw / 1e9)} GB/s (stream triad):", "",
                 "| part | measured µs | bytes (model) | bound µs = bytes / bandwidth | measured / bound |",
                 "|---|---|---|---|---|"]
        for label, t, nbytes in parts:
            bound = nbytes / bw
            lines.append(f"| {label} | {fmt(t * 1e6) if t is not None else '—'} | {fmt(nbytes)} | {fmt(bound * 1e6)} "
                         f"| {fmt(t / bound) if t is not None else '—'} |")
        return lines

    def element(self):
        ft, f = self.seconds("BM_ElementForceTangent"), self.seconds("BM_ElementForce")
        return [f"One `svq_beam2d` element: force and tangent {fmt(ft * 1e9) if ft else '—'} ns, force alone "
                f"{fmt(f * 1e9) if f else '—'} ns (CPU time a call)."]

    def render(self, command):
        o = self.open_loop
        out = [BEGIN, ""] + self.header(command)
        out += ["", "### Against the goals of issue #10", ""] + self.goals()
        out += ["", "### `strand bench newton` over N", "",
                "The default solver (`auto`) and every other one; `solver → used` is what `auto` chose. "
                "Times are wall times of the one process but for the CPU column; \"setup\" is building the scenario "
                "and the System, \"start\" the initial acceleration (a factorization of the mass matrix), inside "
                "\"stepping\"; \"s a step\" is (stepping − start) / steps.", ""]
        out += self.newton_table()
        out += self.memory()
        out += ["", f"`auto` picked: {self.auto_picks()}.", "", "### Linear solvers on the beam's Newton matrix", ""]
        out += self.solver_table("Factorize", "Numeric factorization after the first") + [""]
        out += self.solver_table("Solve", "Solve with the factors") + [""]
        out += self.solver_table("Analyze", "Symbolic analysis") + [""]
        out += self.controlled_table() + [""]
        out += ["### Memory bandwidth and the bound per part", ""] + self.stream() + [""]
        out += self.bandwidth_table() + [""] + self.element()
        out += ["", f"### The open-loop run as a whole process", "",
                f"`{' '.join(['strand'] + o['command'][1:])}`, "
                f"{o['repeats']} runs ({o['steps']} steps, {o['newton_iterations']} Newton iterations, "
                f"{o['equations']} equations, {o['linear_solver']}):", "",
                "| | min | median | max |", "|---|---|---|---|"]
        for key, label in (("process_seconds", "whole process, start to written CSV"),
                           ("run_job_seconds", "run_job (run.json wall_seconds)"),
                           ("stepping_seconds", "stepping (run.json stepping_seconds)")):
            xs = o[key]
            out.append(f"| {label} | {fmt(min(xs) * 1e3)} ms | {fmt(statistics.median(xs) * 1e3)} ms | {fmt(max(xs) * 1e3)} ms |")
        out += ["", END]
        return "\n".join(out) + "\n"


def render(args):
    report = Report(args.out)
    section = report.render(args.command)
    try:
        with open(args.doc, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        fail(f"{args.doc}: {e}")
    if BEGIN in text and END in text and text.index(BEGIN) < text.index(END):
        text = text[:text.index(BEGIN)] + section.rstrip("\n") + text[text.index(END) + len(END):]
    elif BEGIN in text or END in text:
        fail(f"{args.doc}: the markers {BEGIN} and {END} must both be there, in this order")
    else:
        text = text.rstrip("\n") + "\n\n" + section
    with open(args.doc + ".tmp", "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(args.doc + ".tmp", args.doc)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="what", required=True)
    m = sub.add_parser("machine")
    m.add_argument("file")
    m.add_argument("--build-dir", required=True)
    m.add_argument("--phase", choices=["start", "end"], required=True)
    p = sub.add_parser("process")
    p.add_argument("file")
    p.add_argument("--repeats", type=int, required=True)
    p.add_argument("--run-dir", required=True)
    r = sub.add_parser("render")
    r.add_argument("out")
    r.add_argument("doc")
    r.add_argument("--command", default="scripts/bench")
    argv = sys.argv[1:]
    command = argv[argv.index("--") + 1:] if "--" in argv else []
    args = parser.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    args.process_command = command
    if args.what == "process":
        if args.repeats < 1:
            fail("--repeats must be at least 1")
    {"machine": machine, "process": process, "render": render}[args.what](args)


if __name__ == "__main__":
    main()
