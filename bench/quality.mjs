// Quality benchmark (issue #3), run through bench/quality: runs `primseg eval` on every labelled mesh of ../shared/data in
// oracle and automatic modes and prints a table per mesh plus the means.
//
//   bench/quality                 # table on stdout
//   bench/quality --write         # also replace the "## Quality" section of bench/RESULTS.md
//   bench/quality --filter 1230   # only meshes whose path contains the text
//   bench/quality -- --no-smoothness   # everything after "--" goes to every `primseg eval`
//
// Environment: PRIMSEG_BIN (default build/primseg), PRIMSEG_DATA (default ../shared/data).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { replaceResultsSection } from './results-section.mjs';

const scriptPath = fileURLToPath(import.meta.url);
const repo = path.resolve(path.dirname(scriptPath), '..');
const args = process.argv.slice(2);
const dashDash = args.indexOf('--');
const extraEvalArgs = dashDash >= 0 ? args.slice(dashDash + 1) : [];
const ownArgs = dashDash >= 0 ? args.slice(0, dashDash) : args;
const write = ownArgs.includes('--write');
const filterAt = ownArgs.indexOf('--filter');
const filter = filterAt >= 0 ? ownArgs[filterAt + 1] || '' : '';
for (const a of ownArgs) {
  if (a === '--help' || a === '-h') {
    console.log(fs.readFileSync(scriptPath, 'utf8').split('\n').slice(0, 9).join('\n'));
    process.exit(0);
  }
}

const dataDir = path.resolve(process.env.PRIMSEG_DATA || path.join(repo, '..', 'shared', 'data'));
const binary = path.resolve(process.env.PRIMSEG_BIN || path.join(repo, 'build', 'primseg'));
const timeoutSeconds = Number(process.env.PRIMSEG_QUALITY_TIMEOUT || 600);

if (!fs.existsSync(dataDir)) {
  console.log(`bench/quality: skipped, no labelled data at ${dataDir}`);
  process.exit(0);
}
if (!fs.existsSync(binary)) {
  console.error(`bench/quality: ${binary} not found; build first (cmake --build build)`);
  process.exit(1);
}

// Labelled meshes: ABC `<id>_trimesh_<n>.obj` + `<id>_features_<n>.yml`; derived
// `<name>.labels.yml` next to `<name>` or `<name>.obj` (FreeCAD tessellations, labelled STLs).
function findLabelledMeshes(dir) {
  const found = [];
  const walk = (d) => {
    for (const entry of fs
      .readdirSync(d, { withFileTypes: true })
      .sort((a, b) => a.name.localeCompare(b.name))) {
      const full = path.join(d, entry.name);
      if (entry.isDirectory()) {
        walk(full);
        continue;
      }
      let mesh = null;
      if (entry.name.endsWith('.labels.yml')) {
        const base = full.slice(0, -'.labels.yml'.length);
        mesh = [base, base + '.obj', base + '.stl', base + '.off'].find((p) => fs.existsSync(p));
      } else if (/_features_\d+\.yml$/.test(entry.name)) {
        const candidate = full.replace(/_features_(\d+)\.yml$/, '_trimesh_$1.obj');
        if (fs.existsSync(candidate)) mesh = candidate;
      }
      if (mesh) found.push({ mesh, truth: full });
    }
  };
  walk(dir);
  return found.filter((p) => p.mesh.includes(filter) || p.truth.includes(filter));
}

function runEval(pair, modeArgs) {
  const commandArgs = ['eval', pair.mesh, '--truth', pair.truth, ...modeArgs, ...extraEvalArgs];
  const result = spawnSync(binary, commandArgs, {
    encoding: 'utf8',
    timeout: timeoutSeconds * 1000,
    maxBuffer: 64 << 20,
  });
  if (result.error) return { error: String(result.error.message || result.error) };
  if (result.status !== 0) {
    const why = (result.stderr || '').trim().split('\n')[0] || `signal ${result.signal}`;
    return { error: `exit ${result.status}: ${why}` };
  }
  const firstLine = (result.stdout || '').split('\n')[0];
  try {
    return JSON.parse(firstLine);
  } catch (e) {
    return { error: `no JSON line in the output (${firstLine.slice(0, 60)})` };
  }
}

const fmt = (value, digits = 3) =>
  value === null || value === undefined || Number.isNaN(value)
    ? '—'
    : Number(value).toFixed(digits);
const fmtSci = (value) =>
  value === null || value === undefined ? '—' : Number(value).toExponential(1);
const mean = (values) => {
  const v = values.filter((x) => typeof x === 'number' && Number.isFinite(x));
  return v.length ? v.reduce((a, b) => a + b, 0) / v.length : null;
};

const pairs = findLabelledMeshes(dataDir);
if (pairs.length === 0) {
  console.log(`bench/quality: skipped, no labelled meshes under ${dataDir}`);
  process.exit(0);
}

const rows = [];
for (const pair of pairs) {
  const name = path.relative(dataDir, pair.mesh);
  process.stderr.write(`bench/quality: ${name} ...`);
  const oracle = runEval(pair, ['--oracle']);
  const auto = runEval(pair, ['--auto']);
  process.stderr.write(' done\n');
  rows.push({ name, oracle, auto });
}

const header = [
  'mesh',
  'faces',
  'GT segs',
  'mIoU oracle',
  'type acc (segs)',
  'type acc (area)',
  'mIoU auto',
  'count auto / GT',
  'B/D',
  'rms/diag',
  'max/diag',
  'seconds (oracle, auto)',
];
const table = [header];
const errors = [];
for (const { name, oracle, auto } of rows) {
  if (oracle.error) errors.push(`${name} --oracle: ${oracle.error}`);
  if (auto.error) errors.push(`${name} --auto: ${auto.error}`);
  const ok = (r) => !r.error;
  table.push([
    name,
    ok(oracle) ? String(oracle.faces) : ok(auto) ? String(auto.faces) : '—',
    ok(oracle) ? String(oracle.truth_segments) : ok(auto) ? String(auto.truth_segments) : '—',
    ok(oracle) ? fmt(oracle.seg_miou) : 'error',
    ok(oracle) ? fmt(oracle.type_acc_segments) : '—',
    ok(oracle) ? fmt(oracle.type_acc_area) : '—',
    ok(auto) ? fmt(auto.seg_miou) : 'error',
    ok(auto) ? `${auto.clusters} / ${auto.truth_segments}` : '—',
    ok(oracle) ? fmt(oracle.bd_rate, 2) : '—',
    ok(oracle) ? fmtSci(oracle.rms_rel) : '—',
    ok(oracle) ? fmtSci(oracle.max_rel) : '—',
    `${ok(oracle) ? fmt(oracle.seconds, 2) : '—'}, ${ok(auto) ? fmt(auto.seconds, 2) : '—'}`,
  ]);
}
const good = (key, mode) => rows.map((r) => (r[mode].error ? null : r[mode][key]));
const countErrors = rows.map((r) =>
  r.auto.error || !r.auto.truth_segments
    ? null
    : Math.abs(r.auto.clusters / r.auto.truth_segments - 1),
);
const within20 = rows.filter(
  (r) =>
    !r.auto.error &&
    r.auto.truth_segments &&
    Math.abs(r.auto.clusters / r.auto.truth_segments - 1) <= 0.2,
).length;
const means = {
  miouOracle: mean(good('seg_miou', 'oracle')),
  typeSegs: mean(good('type_acc_segments', 'oracle')),
  typeArea: mean(good('type_acc_area', 'oracle')),
  miouAuto: mean(good('seg_miou', 'auto')),
  countError: mean(countErrors),
  bd: mean(good('bd_rate', 'oracle')),
  rms: mean(good('rms_rel', 'oracle')),
  max: mean(good('max_rel', 'oracle')),
  secondsOracle: mean(good('seconds', 'oracle')),
  secondsAuto: mean(good('seconds', 'auto')),
};
table.push([
  `**mean** (${rows.length} meshes)`,
  '',
  '',
  fmt(means.miouOracle),
  fmt(means.typeSegs),
  fmt(means.typeArea),
  fmt(means.miouAuto),
  `mean deviation ${fmt(means.countError === null ? null : 100 * means.countError, 0)} %, ${within20}/${rows.length} within ±20 %`,
  fmt(means.bd, 2),
  fmtSci(means.rms),
  fmtSci(means.max),
  `${fmt(means.secondsOracle, 2)}, ${fmt(means.secondsAuto, 2)}`,
]);
table.push([
  'target',
  '',
  '',
  '≥ 0.90',
  '≥ 0.95',
  '≥ 0.97',
  '≥ 0.85',
  'within ±20 %',
  '',
  '',
  '',
  '',
]);

function markdown(t) {
  const line = (cells) => `| ${cells.join(' | ')} |`;
  return [line(t[0]), line(t[0].map(() => '---')), ...t.slice(1).map(line)].join('\n');
}
function plain(t) {
  const widths = t[0].map((_, c) =>
    Math.max(...t.map((r) => String(r[c]).replace(/\*/g, '').length)),
  );
  return t
    .map((r) => r.map((cell, c) => String(cell).replace(/\*/g, '').padEnd(widths[c])).join('  '))
    .join('\n');
}

const tableText = markdown(table);
console.log(plain(table));
if (errors.length) {
  console.log('\nerrors:');
  for (const e of errors) console.log(`  ${e}`);
}

if (write) {
  const cpuLine = (() => {
    try {
      const m = fs.readFileSync('/proc/cpuinfo', 'utf8').match(/^model name\s*:\s*(.+)$/m);
      return m ? m[1].trim() : os.cpus()[0].model;
    } catch (e) {
      return os.cpus().length ? os.cpus()[0].model : 'unknown CPU';
    }
  })();
  const nproc = (() => {
    const r = spawnSync('nproc', [], { encoding: 'utf8' });
    return r.status === 0 ? r.stdout.trim() : String(os.cpus().length);
  })();
  let commit = '';
  const git = spawnSync('git', ['-C', repo, 'rev-parse', '--short', 'HEAD'], { encoding: 'utf8' });
  if (git.status === 0) commit = git.stdout.trim();
  const command = [
    ...(process.env.PRIMSEG_BIN ? [`PRIMSEG_BIN=${path.relative(repo, binary)}`] : []),
    'bench/quality',
    ...ownArgs.filter((a) => a !== '--write'),
    ...(extraEvalArgs.length ? ['--', ...extraEvalArgs] : []),
  ].join(' ');
  const section = [
    '## Quality',
    '',
    `Measured ${new Date().toISOString().replace(/\.\d+Z$/, 'Z')} on ` +
      `${cpuLine}, nproc ${nproc}; commit ${commit || 'unknown'}; command \`${command}\` ` +
      '(each mesh: `primseg eval MESH --truth LABELS --oracle` and `--auto`).',
    '',
    'Metrics (issue #3): ground truth merges adjacent B-rep faces on the same analytic surface ' +
      '(1e-4 × bbox diagonal); seg mIoU = area-weighted IoU, Hungarian one-to-one matching, mean ' +
      'over ground-truth segments (unmatched = 0); type accuracy over plane/cylinder/sphere/cone ' +
      'segments (by segment: matched cluster type; by area: own cluster type), at the oracle count; ' +
      'B/D, rms/diag (area-weighted) and max/diag at the oracle count; seconds = segmentation only.',
    '',
    tableText,
    '',
    ...(errors.length ? ['Errors:', '', ...errors.map((e) => `- ${e}`), ''] : []),
  ].join('\n');
  const resultsPath = replaceResultsSection(repo, 'Quality', section);
  console.log(
    `\nbench/quality: wrote the Quality section of ${path.relative(process.cwd(), resultsPath)}`,
  );
}
process.exit(errors.length ? 1 : 0);
