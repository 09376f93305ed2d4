// The wasm module under node: same labels as the native CLI on the bundled samples, the merge
// tree re-cut without re-clustering, progress and cancel, and typed errors for bad input.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { before, describe, test } from 'node:test';

import { loadWasm, repoRoot } from './load-module.mjs';

const samplesDir = path.join(repoRoot, 'web', 'public', 'samples');
const SAMPLES = ['cgal/joint.off', 'trimesh/featuretype.STL', 'cgal/fandisk.off'];
const cli =
  process.env.PRIMSEG_CLI ||
  path.join(repoRoot, process.env.PRIMSEG_BUILD_DIR || 'build', 'primseg');

let primseg;
let PrimsegError;
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'primseg-wasm-test-'));

function runCli(sample, extraArgs) {
  assert.ok(
    fs.existsSync(cli),
    `native CLI ${cli} missing: build it first (cmake --build build), or set PRIMSEG_CLI`,
  );
  const out = path.join(tmp, `${path.basename(sample)}-${extraArgs.join('_') || 'auto'}.json`);
  execFileSync(cli, ['segment', path.join(samplesDir, sample), '--json', out, ...extraArgs], {
    stdio: 'pipe',
  });
  return JSON.parse(fs.readFileSync(out, 'utf8'));
}

function readSample(sample) {
  return fs.readFileSync(path.join(samplesDir, sample));
}

before(async () => {
  primseg = await loadWasm();
  ({ PrimsegError } = await import(path.join(repoRoot, 'web', 'src', 'primseg', 'primseg.js')));
});

describe('same result as the native CLI', () => {
  for (const sample of SAMPLES) {
    test(`${sample}: automatic count, labels, types and JSON export`, () => {
      const native = runCli(sample, []);
      const session = primseg.createSession();
      try {
        const mesh = session.loadMesh(readSample(sample), path.basename(sample));
        assert.equal(mesh.faces, native.input.faces);
        assert.equal(mesh.vertices, native.input.vertices);
        assert.equal(mesh.indices.length, 3 * mesh.faces);
        const result = session.segment({});
        assert.ok(result.faceLabels instanceof Uint32Array);
        assert.ok(result.vertexError instanceof Float32Array);
        assert.equal(result.vertexError.length, mesh.vertices);
        assert.equal(result.clusterCount, native.clusters.length);
        assert.deepEqual(Array.from(result.faceLabels), native.face_labels);
        assert.deepEqual(
          result.clusters.map((c) => c.type),
          native.clusters.map((c) => c.type),
        );
        for (let i = 0; i < result.clusters.length; i++) {
          assert.equal(result.clusters[i].faces, native.clusters[i].faces);
          const scale = Math.max(1e-12, native.bbox_diagonal);
          assert.ok(
            Math.abs(result.clusters[i].rms - native.clusters[i].rms) <= 1e-6 * scale,
            `cluster ${i} rms`,
          );
        }
        const exported = JSON.parse(session.resultJson());
        assert.deepEqual(exported.face_labels, native.face_labels);
        assert.deepEqual(Object.keys(exported).sort(), Object.keys(native).sort());
        assert.deepEqual(exported.options, native.options);
        const ply = session.coloredPly();
        assert.ok(ply instanceof Uint8Array);
        assert.match(
          Buffer.from(ply.subarray(0, 300)).toString('latin1'),
          new RegExp(`element face ${mesh.faces}\\n`),
        );
      } finally {
        session.delete();
      }
    });
  }

  test('cutAt(K) on the tree gives the CLI labels of --clusters K', () => {
    const sample = 'trimesh/featuretype.STL';
    const session = primseg.createSession();
    try {
      session.loadMesh(readSample(sample), path.basename(sample));
      const automatic = session.segment({});
      const counts = [Math.max(automatic.tree.minClusterCount, 6), automatic.clusterCount + 7];
      for (const count of counts) {
        const native = runCli(sample, ['--clusters', String(count)]);
        const cut = session.cutAt(count);
        assert.equal(cut.clusterCount, count);
        assert.deepEqual(Array.from(cut.faceLabels), native.face_labels, `K = ${count}`);
      }
      // Back to the automatic count: identical to the first result.
      const again = session.cutAt(automatic.tree.automaticClusterCount);
      assert.deepEqual(Array.from(again.faceLabels), Array.from(automatic.faceLabels));
    } finally {
      session.delete();
    }
  });
});

describe('merge tree, options, progress and cancel', () => {
  test('the tree comes out as typed arrays consistent with the mesh', () => {
    const session = primseg.createSession();
    try {
      const mesh = session.loadMesh(readSample('cgal/joint.off'), 'joint.off');
      const { tree, clusterCount } = session.segment({ stop: 'clusters', clusterCount: 9 });
      assert.equal(clusterCount, 9);
      assert.equal(tree.faceCount, mesh.faces);
      assert.equal(tree.left.length, tree.faceCount - tree.minClusterCount);
      assert.ok(tree.cost instanceof Float32Array && tree.left instanceof Uint32Array);
      for (let i = 0; i < tree.left.length; i++) {
        assert.ok(
          tree.left[i] < tree.faceCount + i && tree.right[i] < tree.faceCount + i,
          `step ${i} refers to a later node`,
        );
      }
      assert.ok(
        tree.automaticClusterCount >= tree.minClusterCount &&
          tree.automaticClusterCount <= tree.faceCount,
      );
    } finally {
      session.delete();
    }
  });

  test('options are applied: planes only gives only planes', () => {
    const session = primseg.createSession();
    try {
      session.loadMesh(readSample('cgal/joint.off'), 'joint.off');
      const result = session.segment({ types: ['plane'], smoothness: false });
      assert.ok(result.clusters.every((c) => c.type === 'plane'));
      assert.deepEqual(result.options.types, ['plane']);
      assert.equal(result.options.smoothness, false);
    } finally {
      session.delete();
    }
  });

  test('progress is reported in [0, 1] and returning false cancels', () => {
    const session = primseg.createSession();
    try {
      session.loadMesh(readSample('cgal/fandisk.off'), 'fandisk.off');
      const fractions = [];
      session.segment({}, (fraction) => {
        fractions.push(fraction);
        return true;
      });
      assert.ok(fractions.length >= 5, `${fractions.length} progress calls`);
      assert.ok(fractions.every((f) => f >= 0 && f <= 1));
      for (let i = 1; i < fractions.length; i++) assert.ok(fractions[i] >= fractions[i - 1]);

      let calls = 0;
      assert.throws(
        () => session.segment({}, () => ++calls < 3),
        (error) => error instanceof PrimsegError && error.code === 'cancelled',
      );
      // The session is still usable after a cancel.
      assert.ok(session.segment({ stop: 'clusters', clusterCount: 20 }).clusterCount === 20);
    } finally {
      session.delete();
    }
  });
});

describe('typed errors for bad input', () => {
  const expectError = (fn, code, pattern) =>
    assert.throws(fn, (error) => {
      assert.ok(error instanceof PrimsegError, `not a PrimsegError: ${error}`);
      assert.ok(error instanceof Error);
      assert.equal(error.code, code);
      if (pattern) assert.match(error.message, pattern);
      return true;
    });

  test('bad bytes come back as PrimsegError with the core code and message', () => {
    const session = primseg.createSession();
    try {
      expectError(
        () => session.loadMesh(new Uint8Array(0), 'empty.stl'),
        'empty_file',
        /empty\.stl/,
      );
      const header = new Uint8Array(84);
      new DataView(header.buffer).setUint32(80, 1000, true);
      expectError(() => session.loadMesh(header, 'short.stl'), 'truncated', /short\.stl/);
      expectError(
        () =>
          session.loadMesh(
            new TextEncoder().encode('OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n'),
            'bad-index.off',
          ),
        'index_out_of_range',
        /bad-index\.off/,
      );
      expectError(
        () =>
          session.loadMesh(
            new TextEncoder().encode('v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n'),
            'nan.obj',
          ),
        'non_finite_coordinate',
      );
      expectError(() => session.loadMesh(new Uint8Array([1, 2, 3]), 'mesh.xyz'), 'unknown_format');
      expectError(() => session.loadMesh('not bytes', 'x.stl'), 'invalid_option');
    } finally {
      session.delete();
    }
  });

  test('a failed load keeps the previous mesh and its tree', () => {
    const session = primseg.createSession();
    try {
      session.loadMesh(readSample('cgal/joint.off'), 'joint.off');
      const first = session.segment({});
      expectError(() => session.loadMesh(new Uint8Array(0), 'empty.off'), 'empty_file');
      const cut = session.cutAt(first.clusterCount);
      assert.deepEqual(Array.from(cut.faceLabels), Array.from(first.faceLabels));
      assert.equal(JSON.parse(session.resultJson()).input.file, 'joint.off');
    } finally {
      session.delete();
    }
  });

  test('bad options and calls out of order are typed errors, not crashes', () => {
    const session = primseg.createSession();
    try {
      expectError(() => session.segment({}), 'no_faces', /loadMesh/);
      expectError(() => session.cutAt(3), 'invalid_option');
      session.loadMesh(readSample('cgal/joint.off'), 'joint.off');
      expectError(() => session.segment({ types: ['torus'] }), 'invalid_option', /torus/);
      expectError(() => session.segment({ types: [] }), 'invalid_option');
      expectError(() => session.segment({ stop: 'clusters', clusterCount: 0 }), 'invalid_option');
      expectError(() => session.segment({ stop: 'error', maxError: -1 }), 'invalid_option');
      expectError(() => session.cutAt(2.5), 'invalid_option');
    } finally {
      session.delete();
    }
  });
});
