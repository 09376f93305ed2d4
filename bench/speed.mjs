// Speed benchmark (issue #5), run through bench/speed (which builds bench_speed and the wasm
// module first). Every case runs in its own process, so peak memory is per case.
//
//   bench/speed                  # all cases, table on stdout
//   bench/speed --quick          # skip the 1.6M-face case
//   bench/speed --filter turned  # only cases whose name contains the text
//   bench/speed --repeat 3       # best of 3 native runs per case (the machine is shared)
//   bench/speed --no-wasm        # native only
//   bench/speed --write          # also replace the "## Speed" section of bench/RESULTS.md
//
// Environment: PRIMSEG_DATA (default ../shared/data), TMPDIR (generated meshes, deleted after).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { replaceResultsSection } from './results-section.mjs';

const scriptPath = fileURLToPath(import.meta.url);
const repo = path.resolve(path.dirname(scriptPath), '..');
const args = process.argv.slice(2);
const optionValue = (name, fallback) => {
  const at = args.indexOf(name);
  return at >= 0 && at + 1 < args.length ? args[at + 1] : fallback;
};

function statusKilobytes(field) {
  const match = fs
    .readFileSync('/proc/self/status', 'utf8')
    .match(new RegExp(`^${field}:\\s+(\\d+)`, 'm'));
  return match ? Number(match[1]) : -1;
}

// Child mode: time the wasm module under node on one file and print one JSON line.
async function wasmCase(wasmDir, file, recut) {
  globalThis.require ??= createRequire(import.meta.url);
  globalThis.__dirname ??= wasmDir;
  const { default: createModule } = await import(
    pathToFileURL(path.join(wasmDir, 'primseg_wasm.js')).href
  );
  const { loadPrimseg } = await import(
    pathToFileURL(path.join(repo, 'web', 'src', 'primseg', 'primseg.js')).href
  );
  const primseg = await loadPrimseg(createModule, {
    wasmBinary: fs.readFileSync(path.join(wasmDir, 'primseg_wasm.wasm')),
  });
  const session = primseg.createSession();
  const t0 = performance.now();
  const bytes = fs.readFileSync(file);
  const mesh = session.loadMesh(bytes, path.basename(file));
  const t1 = performance.now();
  const result = session.segment({});
  const t2 = performance.now();
  const json = session.resultJson();
  const t3 = performance.now();
  const recutResult = recut > 0 ? session.cutAt(recut) : null;
  const t4 = performance.now();
  session.delete();
  console.log(
    JSON.stringify({
      faces: mesh.faceCount ?? mesh.faces ?? null,
      load_build_s: (t1 - t0) / 1000,
      segment_s: (t2 - t1) / 1000,
      output_s: (t3 - t2) / 1000,
      total_s: (t3 - t0) / 1000,
      recut_full_s: recutResult ? (t4 - t3) / 1000 : null,
      clusters: result.clusters.length,
      json_bytes: json.length,
      peak_rss_kb: statusKilobytes('VmHWM'),
    }),
  );
}

if (args[0] === '--wasm-case') {
  await wasmCase(args[1], args[2], Number(args[3] || 0));
  process.exit(0);
}

if (args.includes('--help') || args.includes('-h')) {
  console.log(fs.readFileSync(scriptPath, 'utf8').split('\n').slice(0, 11).join('\n'));
  process.exit(0);
}

const bench = path.resolve(
  optionValue('--bench', path.join(repo, 'build-speed', 'bench', 'bench_speed')),
);
const wasmDir = args.includes('--no-wasm') ? null : optionValue('--wasm-dir', null);
const quick = args.includes('--quick');
const write = args.includes('--write');
const filter = optionValue('--filter', '');
const repeat = Math.max(1, Number(optionValue('--repeat', '1')) || 1);
const dataDir = path.resolve(process.env.PRIMSEG_DATA || path.join(repo, '..', 'shared', 'data'));
if (!fs.existsSync(bench)) {
  console.error(`bench/speed: ${bench} not found (bench/speed builds it)`);
  process.exit(1);
}

// Synthetic cases first (generated, known primitives), then the real samples when present.
const cases = [
  {
    name: 'turned part 100k',
    kind: 'turned',
    faces: 100000,
    fixed: 9,
    recut: 20,
    wasm: true,
    scaling: true,
  },
  { name: 'turned part 400k', kind: 'turned', faces: 400000, fixed: 9, recut: 20, scaling: true },
  {
    name: 'turned part 1.6M',
    kind: 'turned',
    faces: 1600000,
    fixed: 9,
    recut: 20,
    scaling: true,
    large: true,
  },
  { name: 'bumpy torus 100k (organic)', kind: 'bumpy', faces: 100000, fixed: 50, recut: 100 },
  { name: 'bumpy torus 400k (organic)', kind: 'bumpy', faces: 400000, fixed: 50, recut: 100 },
];
const samples = [
  ['abc/00000006_d4fe04f0f5f84b52bd4f10e4_trimesh_001.obj', 15, true],
  ['fusion360_brepnet/30274_ca0d10b2_1.freecad_tess.obj', 109, false],
  ['common-3d-test-models/rocker-arm.obj', 20, false],
  ['cgal/blade.off', 20, false],
  ['cgal/fandisk.off', 20, true],
];
for (const [relative, fixed, wasm] of samples) {
  const file = path.join(dataDir, relative);
  if (fs.existsSync(file)) cases.push({ name: relative, file, fixed, recut: fixed + 10, wasm });
  else console.error(`bench/speed: skipping ${relative} (not in ${dataDir})`);
}
const selected = cases.filter((c) => c.name.includes(filter) && !(quick && c.large));

function runJson(command, commandArgs) {
  const result = spawnSync(command, commandArgs, { encoding: 'utf8', maxBuffer: 64 << 20 });
  if (result.error || result.status !== 0) {
    throw new Error(
      `${path.basename(command)} ${commandArgs.join(' ')}: ` +
        `${result.error ? result.error.message : (result.stderr || '').trim() || `exit ${result.status}`}`,
    );
  }
  return JSON.parse(result.stdout.trim().split('\n').pop());
}

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'primseg-speed-'));
const rows = [];
const errors = [];
try {
  for (const c of selected) {
    try {
      let file = c.file;
      let known = 0;
      if (c.kind) {
        file = path.join(tmp, `${c.kind}-${c.faces}.stl`);
        known = runJson(bench, ['generate', c.kind, String(c.faces), file]).known_primitives;
      }
      process.stderr.write(`bench/speed: ${c.name} ...`);
      let native = null;
      for (let r = 0; r < repeat; ++r) {
        const run = runJson(bench, [
          'run',
          file,
          '--clusters',
          String(c.fixed),
          '--recut',
          String(c.recut),
          ...(known ? ['--known', String(known)] : []),
        ]);
        if (!native || run.total_s < native.total_s) native = run;
      }
      let wasm = null;
      if (wasmDir && c.wasm) {
        try {
          wasm = runJson(process.execPath, [
            scriptPath,
            '--wasm-case',
            wasmDir,
            file,
            String(c.recut),
          ]);
        } catch (error) {
          errors.push(`${c.name} (wasm): ${error.message}`);
        }
      }
      process.stderr.write(` ${native.total_s.toFixed(2)} s\n`);
      rows.push({ ...c, native, wasm });
      if (c.kind) fs.rmSync(file, { force: true });
    } catch (error) {
      process.stderr.write(' failed\n');
      errors.push(`${c.name}: ${error.message}`);
    }
  }
} finally {
  fs.rmSync(tmp, { recursive: true, force: true });
}

// Least squares slope of log(time) against log(faces).
function exponent(points) {
  if (points.length < 2) return null;
  const xs = points.map((p) => Math.log(p[0])),
    ys = points.map((p) => Math.log(p[1]));
  const mx = xs.reduce((a, b) => a + b) / xs.length,
    my = ys.reduce((a, b) => a + b) / ys.length;
  let sxy = 0,
    sxx = 0;
  for (let i = 0; i < xs.length; ++i) {
    sxy += (xs[i] - mx) * (ys[i] - my);
    sxx += (xs[i] - mx) ** 2;
  }
  return sxx > 0 ? sxy / sxx : null;
}

const s = (x) => (x === null || x === undefined ? '—' : x < 0.1 ? x.toFixed(3) : x.toFixed(2));
const ms = (x) => (x === null || x === undefined ? '—' : (x * 1000).toFixed(x < 0.01 ? 2 : 1));
const header = [
  'case',
  'faces',
  'load',
  'build',
  'cluster',
  'cut+refit',
  'output',
  'total',
  'total CPU',
  'faces/s',
  'clusters auto (known)',
  `fixed K: cut+out`,
  're-cut labels ms',
  're-cut full ms',
  'peak RSS MB',
  'bytes/face',
];
const lines = [`| ${header.join(' | ')} |`, `| ${header.map(() => '---').join(' | ')} |`];
for (const row of rows) {
  const n = row.native;
  lines.push(
    `| ${[
      row.name,
      n.faces,
      s(n.load_s),
      s(n.build_s),
      s(n.cluster_s),
      s(n.cut_s),
      s(n.output_s),
      s(n.total_s),
      s(n.total_cpu_s),
      Math.round(n.faces / n.total_s).toLocaleString('en-US'),
      `${n.clusters}${n.known_primitives ? ` (${n.known_primitives})` : ''}: ${n.types}`,
      `K=${n.fixed_clusters}: ${s(n.fixed_cut_output_s)}`,
      ms(n.recut_labels_s),
      ms(n.recut_full_s),
      (n.peak_rss_kb / 1024).toFixed(0),
      Math.round((n.peak_rss_kb * 1024) / n.faces),
    ].join(' | ')} |`,
  );
}
const wasmRows = rows.filter((r) => r.wasm);
const wasmLines = [];
if (wasmRows.length) {
  const wasmHeader = [
    'case',
    'faces',
    'native total s',
    'wasm total s',
    'wasm / native',
    'wasm load+build',
    'wasm segment',
    'wasm output',
    'wasm re-cut full ms',
    'wasm peak RSS MB',
  ];
  wasmLines.push(`| ${wasmHeader.join(' | ')} |`, `| ${wasmHeader.map(() => '---').join(' | ')} |`);
  for (const row of wasmRows) {
    const w = row.wasm,
      n = row.native;
    wasmLines.push(
      `| ${[
        row.name,
        n.faces,
        s(n.total_s),
        s(w.total_s),
        (w.total_s / n.total_s).toFixed(2) + '×',
        s(w.load_build_s),
        s(w.segment_s),
        s(w.output_s),
        ms(w.recut_full_s),
        (w.peak_rss_kb / 1024).toFixed(0),
      ].join(' | ')} |`,
    );
  }
}
const scalingRows = rows.filter((r) => r.scaling);
const wallExponent = exponent(scalingRows.map((r) => [r.native.faces, r.native.total_s]));
const cpuExponent = exponent(scalingRows.map((r) => [r.native.faces, r.native.total_cpu_s]));
const clusterExponent = exponent(scalingRows.map((r) => [r.native.faces, r.native.cluster_cpu_s]));
const find = (name) => rows.find((r) => r.name === name);
const targets = [];
const t100k = find('turned part 100k'),
  t16m = find('turned part 1.6M');
if (t100k) {
  targets.push(
    `- 100k faces, automatic, native end to end: ${s(t100k.native.total_s)} s (CPU ${s(t100k.native.total_cpu_s)} s); target ≤ 1.0 s`,
  );
  targets.push(
    `- re-cut at a new count, 100k faces: labels ${ms(t100k.native.recut_labels_s)} ms, full cut + refine + refit ${ms(t100k.native.recut_full_s)} ms; target ≤ 30 ms`,
  );
  if (t100k.wasm)
    targets.push(
      `- wasm in node vs native, 100k faces: ${(t100k.wasm.total_s / t100k.native.total_s).toFixed(2)}×; target ≤ 1.8×`,
    );
}
if (t16m) {
  targets.push(
    `- 1.6M faces, native end to end: ${s(t16m.native.total_s)} s (CPU ${s(t16m.native.total_cpu_s)} s); target ≤ 20 s`,
  );
  targets.push(
    `- 1.6M faces, peak memory: ${Math.round((t16m.native.peak_rss_kb * 1024) / t16m.native.faces)} bytes per face; target ≤ 1024`,
  );
}
if (wallExponent !== null) {
  targets.push(
    `- scaling exponent 100k → ${t16m ? '1.6M' : '400k'} (least squares of log t vs log F): ` +
      `wall ${wallExponent.toFixed(3)}, CPU ${cpuExponent.toFixed(3)} (clustering alone ${clusterExponent.toFixed(3)}); target ≤ 1.15`,
  );
}
const tableText = [...lines, '', ...(wasmLines.length ? [...wasmLines, ''] : []), ...targets].join(
  '\n',
);
console.log(`\n${tableText}`);
for (const e of errors) console.error(`bench/speed: ${e}`);

if (write) {
  const cpuModel = (os.cpus()[0] || {}).model || 'unknown CPU';
  const nproc = (() => {
    const r = spawnSync('nproc', [], { encoding: 'utf8' });
    return r.status === 0 ? r.stdout.trim() : String(os.cpus().length);
  })();
  const git = spawnSync('git', ['-C', repo, 'rev-parse', '--short', 'HEAD'], { encoding: 'utf8' });
  const commit = git.status === 0 ? git.stdout.trim() : 'unknown';
  const loadAverage = os
    .loadavg()
    .map((x) => x.toFixed(1))
    .join(' ');
  const command = [
    'bench/speed',
    ...args.filter(
      (a) =>
        a !== '--write' && a !== '--bench' && a !== bench && a !== '--wasm-dir' && a !== wasmDir,
    ),
  ].join(' ');
  const section = [
    '## Speed',
    '',
    `Measured ${new Date().toISOString().replace(/\.\d+Z$/, 'Z')} on ${cpuModel}, nproc ${nproc} ` +
      `(load average at the end ${loadAverage}: the machine is shared, so CPU seconds are given ` +
      `beside wall seconds); commit ${commit}; command \`${command}\`${repeat > 1 ? ` (best of ${repeat})` : ''}.`,
    '',
    'Seconds per stage, single-threaded, each case in its own process: load = parse the file ' +
      '(generated meshes are written to a binary STL first and read back), build = weld + ' +
      'adjacency, cluster = the whole merge tree + automatic count, cut+refit = cut at the ' +
      'automatic count + boundary refinement + nonlinear refit, output = the JSON result; ' +
      'total = all of them (automatic mode, end to end). Fixed K = cut + refit + output at K on ' +
      'the same tree (the tree does not depend on the stop rule). Re-cut = another count on the ' +
      'existing tree: labels only (cutTree) and the full cutMergeTree the slider calls. ' +
      '"turned part" = a generated lathe part (3 planes, 4 cylinders, 1 cone, 1 sphere cap), ' +
      '"bumpy torus" = a generated organic surface.',
    '',
    tableText,
    '',
    ...(errors.length ? ['Errors:', '', ...errors.map((e) => `- ${e}`), ''] : []),
  ].join('\n');
  const resultsPath = replaceResultsSection(repo, 'Speed', section, 'Profile and changes');
  console.log(
    `\nbench/speed: wrote the Speed section of ${path.relative(process.cwd(), resultsPath)}`,
  );
}
process.exit(errors.length ? 1 : 0);
