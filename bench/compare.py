#!/usr/bin/env python3
"""Today's build against an earlier commit, in one run: these machines drift 2x in speed within a day, so a speed
claim is a ratio of two builds measured side by side, their runs interleaved (before, now, before, now, ...).

    bench/compare.py REV [--bench NAME[:FILTER]]... [--cli 'ARGS']... [--runs N] [--build DIR]

REV (any git revision) is built once into /tmp/graspkit-compare/<commit>/ (a worktree of this repository, a Release
build of just the targets asked for); today's binaries come from --build (default build/, built by the caller).
--bench runs a Google Benchmark binary of bench/ in both builds (FILTER: its --benchmark_filter) and compares
each benchmark's real time, and its counters; --cli runs `graspkit ARGS` in both and compares the JSON's time_ms
(and candidates per second when the answer has `candidates`), adding --json when ARGS lack it. Each figure is the
median over the runs; the ratio is now / before (below 1: faster now; for rates, above 1: faster now).

Examples:
    bench/compare.py 0278efc --bench bench_split:BM_Split_graspkit/2
    bench/compare.py HEAD~3 --cli 'plan tests/data/ycb_006_mustard_bottle.obj --hand barrett --threads 1 --exhaustive'
"""
import argparse
import json
import os
import shlex
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, text=True, **kw)


def build_revision(rev, targets):
    """The build directory of `rev` with `targets` built (a worktree under /tmp, kept between calls)."""
    commit = run(['git', '-C', ROOT, 'rev-parse', '--verify', rev + '^{commit}'], capture_output=True).stdout.strip()
    source = os.path.join('/tmp/graspkit-compare', commit[:12])
    if not os.path.isdir(source):
        os.makedirs(os.path.dirname(source), exist_ok=True)
        run(['git', '-C', ROOT, 'worktree', 'add', '--detach', source, commit], capture_output=True)
    build = os.path.join(source, 'build')
    run(['cmake', '-S', source, '-B', build, '-DCMAKE_BUILD_TYPE=Release', '-DGRASPKIT_BUILD_TESTS=ON'],
        stdout=subprocess.DEVNULL)
    print('building %s (%s) in %s ...' % (rev, commit[:12], build), file=sys.stderr)
    run(['cmake', '--build', build, '-j%d' % os.cpu_count(), '--target'] + targets, stdout=subprocess.DEVNULL)
    return build


def benchmark_figures(binary, flt):
    """{benchmark name: {figure: value}} of one run of a Google Benchmark binary."""
    cmd = [binary, '--benchmark_format=json']
    if flt:
        cmd.append('--benchmark_filter=' + flt)
    out = json.loads(run(cmd, capture_output=True, cwd=ROOT).stdout)
    figures = {}
    for b in out['benchmarks']:
        if b.get('run_type', 'iteration') != 'iteration':
            continue
        f = {'real_time_' + b.get('time_unit', 'ns'): b['real_time']}
        for key, value in b.items():  # user counters sit beside the standard fields
            if key not in ('real_time', 'cpu_time', 'iterations', 'repetitions', 'repetition_index', 'threads',
                           'family_index', 'per_family_instance_index') and isinstance(value, (int, float)):
                f[key] = value
        figures[b['name']] = f
    return figures


def cli_figures(binary, args):
    argv = shlex.split(args)
    if '--json' not in argv:
        argv.append('--json')
    out = json.loads(run([binary] + argv, capture_output=True, cwd=ROOT).stdout)
    f = {'time_ms': out['time_ms']}
    if 'candidates' in out and out['time_ms'] > 0:
        f['candidates_per_s'] = out['candidates'] / (out['time_ms'] / 1e3)
    return {args: f}


def compare(label, measure_before, measure_now, runs):
    samples = {'before': {}, 'now': {}}
    for _ in range(runs):  # interleaved, so that a slow spell of the machine hits both alike
        for side, measure in (('before', measure_before), ('now', measure_now)):
            for name, figures in measure().items():
                for figure, value in figures.items():
                    samples[side].setdefault((name, figure), []).append(value)
    print('\n%s (median of %d interleaved runs; ratio = now / before)' % (label, runs))
    print('%-60s %-26s %14s %14s %8s' % ('', 'figure', 'before', 'now', 'ratio'))
    for key in sorted(samples['now']):
        if key not in samples['before']:
            print('%-60s %-26s %14s %14.4g %8s' % (key[0][:60], key[1], '-', statistics.median(samples['now'][key]), '-'))
            continue
        before, now = statistics.median(samples['before'][key]), statistics.median(samples['now'][key])
        ratio = now / before if before else float('nan')
        print('%-60s %-26s %14.4g %14.4g %8.3f' % (key[0][:60], key[1], before, now, ratio))


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('rev')
    p.add_argument('--bench', action='append', default=[], help='NAME[:FILTER], e.g. bench_plan:franka')
    p.add_argument('--cli', action='append', default=[], help="graspkit's arguments, quoted")
    p.add_argument('--runs', type=int, default=5)
    p.add_argument('--build', default=os.path.join(ROOT, 'build'), help="today's build directory")
    a = p.parse_args()
    if not a.bench and not a.cli:
        p.error('nothing to compare: give --bench or --cli')
    benches = [tuple(b.split(':', 1)) if ':' in b else (b, '') for b in a.bench]
    targets = [name for name, _ in benches] + (['graspkit_cli'] if a.cli else [])
    before = build_revision(a.rev, targets)
    for name, flt in benches:
        paths = [os.path.join(d, 'bench', name) for d in (before, a.build)]
        for path in paths:
            if not os.access(path, os.X_OK):
                sys.exit('no benchmark %s (build it first, or the revision has none)' % path)
        compare('%s %s' % (name, flt), lambda: benchmark_figures(paths[0], flt),
                lambda: benchmark_figures(paths[1], flt), a.runs)
    for args in a.cli:
        binaries = [os.path.join(d, 'cli', 'graspkit') for d in (before, a.build)]
        compare('graspkit ' + args, lambda: cli_figures(binaries[0], args), lambda: cli_figures(binaries[1], args),
                a.runs)


if __name__ == '__main__':
    main()
