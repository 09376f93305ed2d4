// Translucent overlays of the fitted primitives, trimmed to each cluster's extent:
//   plane    → convex hull of the cluster's vertices projected into the plane
//   cylinder → the surface between the cluster's axial extent, over its angular extent
//   cone     → the same on the cone (apex side clamped at the apex)
//   sphere   → a cap around the cluster's mean direction covering its angular extent
// plus axis lines for cylinders and cones. Built from the mesh and labels the page already has,
// so nothing extra crosses the worker boundary.
import * as THREE from 'three';

export const OVERLAY_TYPES = ['plane', 'cylinder', 'sphere', 'cone'];

const vec = (a) => new THREE.Vector3(a[0], a[1], a[2]);

function isFiniteVector(a) {
  return Array.isArray(a) && a.length === 3 && a.every(Number.isFinite);
}

function basisAround(axis) {
  const helper = Math.abs(axis.x) < 0.9 ? new THREE.Vector3(1, 0, 0) : new THREE.Vector3(0, 1, 0);
  const u = new THREE.Vector3().crossVectors(axis, helper).normalize();
  const v = new THREE.Vector3().crossVectors(axis, u).normalize();
  return { u, v };
}

/** Vertex ids of every cluster (each vertex once per cluster it touches). */
export function clusterVertexLists(indices, labels, clusterCount) {
  const sets = Array.from({ length: clusterCount }, () => new Set());
  for (let f = 0; f < labels.length; f++) {
    const set = sets[labels[f]];
    if (!set) continue;
    set.add(indices[f * 3]);
    set.add(indices[f * 3 + 1]);
    set.add(indices[f * 3 + 2]);
  }
  return sets.map((set) => Array.from(set));
}

function convexHull2d(points) {
  // Andrew's monotone chain; points are [x, y] pairs.
  const sorted = points.slice().sort((a, b) => a[0] - b[0] || a[1] - b[1]);
  if (sorted.length < 3) return sorted;
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const lower = [];
  for (const p of sorted) {
    while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], p) <= 0)
      lower.pop();
    lower.push(p);
  }
  const upper = [];
  for (let i = sorted.length - 1; i >= 0; i--) {
    const p = sorted[i];
    while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], p) <= 0)
      upper.pop();
    upper.push(p);
  }
  upper.pop();
  lower.pop();
  return lower.concat(upper);
}

/** Start angle and span covering all `angles` (radians), leaving out their largest gap. */
function angularExtent(angles) {
  if (angles.length < 2) return { start: 0, span: 2 * Math.PI };
  const sorted = Float64Array.from(angles).sort();
  let bestGap = sorted[0] + 2 * Math.PI - sorted[sorted.length - 1];
  let start = sorted[0];
  for (let i = 1; i < sorted.length; i++) {
    const gap = sorted[i] - sorted[i - 1];
    if (gap > bestGap) {
      bestGap = gap;
      start = sorted[i];
    }
  }
  // A small gap is just the tessellation of a full revolution.
  if (bestGap < Math.PI / 8) return { start: 0, span: 2 * Math.PI };
  return { start, span: 2 * Math.PI - bestGap };
}

function vertexAt(positions, i, out) {
  return out.set(positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2]);
}

function gridGeometry(columns, rows, pointAt) {
  const positions = [];
  const index = [];
  for (let r = 0; r <= rows; r++) {
    for (let c = 0; c <= columns; c++) {
      const p = pointAt(c / columns, r / rows);
      positions.push(p.x, p.y, p.z);
    }
  }
  for (let r = 0; r < rows; r++) {
    for (let c = 0; c < columns; c++) {
      const a = r * (columns + 1) + c;
      const b = a + 1;
      const d = a + columns + 1;
      const e = d + 1;
      index.push(a, b, e, a, e, d);
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  geometry.setIndex(index);
  geometry.computeVertexNormals();
  return geometry;
}

function planeGeometry(primitive, vertexIds, positions) {
  if (!isFiniteVector(primitive.point) || !isFiniteVector(primitive.normal)) return null;
  const origin = vec(primitive.point);
  const normal = vec(primitive.normal).normalize();
  const { u, v } = basisAround(normal);
  const p = new THREE.Vector3();
  const points = vertexIds.map((id) => {
    vertexAt(positions, id, p).sub(origin);
    return [p.dot(u), p.dot(v)];
  });
  const hull = convexHull2d(points);
  if (hull.length < 3) return null;
  const corner = (q) => origin.clone().addScaledVector(u, q[0]).addScaledVector(v, q[1]);
  const flat = [];
  const centre = hull.reduce(
    (acc, q) => [acc[0] + q[0] / hull.length, acc[1] + q[1] / hull.length],
    [0, 0],
  );
  const c = corner(centre);
  for (let i = 0; i < hull.length; i++) {
    const a = corner(hull[i]);
    const b = corner(hull[(i + 1) % hull.length]);
    flat.push(c.x, c.y, c.z, a.x, a.y, a.z, b.x, b.y, b.z);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
  geometry.computeVertexNormals();
  return geometry;
}

/** Axial range and angular extent of the cluster's vertices around an axis through `origin`. */
function revolutionExtent(origin, axis, vertexIds, positions) {
  const { u, v } = basisAround(axis);
  const p = new THREE.Vector3();
  let tMin = Infinity;
  let tMax = -Infinity;
  const angles = [];
  for (const id of vertexIds) {
    vertexAt(positions, id, p).sub(origin);
    const t = p.dot(axis);
    tMin = Math.min(tMin, t);
    tMax = Math.max(tMax, t);
    const x = p.dot(u);
    const y = p.dot(v);
    if (x * x + y * y > 0) angles.push(Math.atan2(y, x));
  }
  return { u, v, tMin, tMax, ...angularExtent(angles) };
}

function revolutionGeometry(origin, axis, extent, radiusAt) {
  const { u, v, tMin, tMax, start, span } = extent;
  if (!(tMax > tMin)) return null;
  const columns = Math.max(8, Math.ceil(span / (Math.PI / 32)));
  return gridGeometry(columns, 1, (s, r) => {
    const angle = start + span * s;
    const t = tMin + (tMax - tMin) * r;
    const radius = radiusAt(t);
    return origin
      .clone()
      .addScaledVector(axis, t)
      .addScaledVector(u, radius * Math.cos(angle))
      .addScaledVector(v, radius * Math.sin(angle));
  });
}

function axisLine(origin, axis, tMin, tMax, overshoot) {
  const a = origin.clone().addScaledVector(axis, tMin - overshoot);
  const b = origin.clone().addScaledVector(axis, tMax + overshoot);
  return new THREE.BufferGeometry().setFromPoints([a, b]);
}

function sphereGeometry(primitive, vertexIds, positions) {
  if (!isFiniteVector(primitive.center) || !(primitive.radius > 0)) return null;
  const centre = vec(primitive.center);
  const p = new THREE.Vector3();
  const mean = new THREE.Vector3();
  const directions = vertexIds.map((id) => {
    const d = vertexAt(positions, id, p).sub(centre).normalize().clone();
    mean.add(d);
    return d;
  });
  let capAngle = Math.PI;
  if (mean.length() > 1e-6 * directions.length) {
    mean.normalize();
    capAngle = 0;
    for (const d of directions)
      capAngle = Math.max(capAngle, Math.acos(Math.min(1, Math.max(-1, d.dot(mean)))));
    if (capAngle > 0.95 * Math.PI) capAngle = Math.PI;
  } else {
    mean.set(0, 0, 1);
  }
  const { u, v } = basisAround(mean);
  const rows = Math.max(4, Math.ceil(capAngle / (Math.PI / 24)));
  return gridGeometry(48, rows, (s, r) => {
    const polar = capAngle * r;
    const azimuth = 2 * Math.PI * s;
    const sinPolar = Math.sin(polar);
    return centre
      .clone()
      .addScaledVector(mean, primitive.radius * Math.cos(polar))
      .addScaledVector(u, primitive.radius * sinPolar * Math.cos(azimuth))
      .addScaledVector(v, primitive.radius * sinPolar * Math.sin(azimuth));
  });
}

function overlayMaterial(rgb) {
  return new THREE.MeshStandardMaterial({
    // Lighter than the cluster's own colour, so the fitted surface reads as a layer over the mesh.
    color: new THREE.Color()
      .setRGB(rgb[0] / 255, rgb[1] / 255, rgb[2] / 255, THREE.SRGBColorSpace)
      .lerp(new THREE.Color(1, 1, 1), 0.45),
    transparent: true,
    opacity: 0.38,
    side: THREE.DoubleSide,
    depthWrite: false,
    roughness: 0.6,
    metalness: 0.0,
    // Pulled towards the camera so that it does not fight with the mesh it lies on.
    polygonOffset: true,
    polygonOffsetFactor: -2,
    polygonOffsetUnits: -4,
  });
}

/**
 * @param {{positions: Float32Array, indices: Uint32Array, bboxDiagonal: number}} mesh
 * @param {object} result segmentation from wasm
 * @returns {{group: THREE.Group, byType: Object<string, THREE.Group>, axes: THREE.Group}}
 */
export function buildOverlays(mesh, result) {
  const group = new THREE.Group();
  group.name = 'primitive-overlays';
  const byType = {};
  for (const type of OVERLAY_TYPES) {
    byType[type] = new THREE.Group();
    byType[type].name = `overlay-${type}`;
    group.add(byType[type]);
  }
  const axes = new THREE.Group();
  axes.name = 'overlay-axes';
  group.add(axes);
  const axisMaterial = new THREE.LineBasicMaterial({
    color: 0x1b1f2a,
    depthTest: false,
    transparent: true,
    opacity: 0.8,
  });

  const lists = clusterVertexLists(mesh.indices, result.faceLabels, result.clusters.length);
  const overshoot = 0.03 * (mesh.bboxDiagonal || 1);
  for (const cluster of result.clusters) {
    const ids = lists[cluster.id];
    if (!ids || ids.length < 3) continue;
    const primitive = cluster.primitive;
    const rgb = [0, 1, 2].map((k) => result.clusterColors[cluster.id * 3 + k]);
    let geometry = null;
    if (primitive.type === 'plane') {
      geometry = planeGeometry(primitive, ids, mesh.positions);
    } else if (primitive.type === 'sphere') {
      geometry = sphereGeometry(primitive, ids, mesh.positions);
    } else if (primitive.type === 'cylinder' || primitive.type === 'cone') {
      const isCone = primitive.type === 'cone';
      const originArray = isCone ? primitive.apex : primitive.point;
      if (!isFiniteVector(originArray) || !isFiniteVector(primitive.axis)) continue;
      if (
        isCone
          ? !(primitive.halfAngle > 0 && primitive.halfAngle < Math.PI / 2)
          : !(primitive.radius > 0)
      )
        continue;
      const origin = vec(originArray);
      const axis = vec(primitive.axis).normalize();
      const extent = revolutionExtent(origin, axis, ids, mesh.positions);
      if (isCone) extent.tMin = Math.max(0, extent.tMin);
      const tanHalf = isCone ? Math.tan(primitive.halfAngle) : 0;
      geometry = revolutionGeometry(origin, axis, extent, (t) =>
        isCone ? t * tanHalf : primitive.radius,
      );
      if (extent.tMax > extent.tMin) {
        const line = new THREE.Line(
          axisLine(origin, axis, extent.tMin, extent.tMax, overshoot),
          axisMaterial,
        );
        line.renderOrder = 3;
        line.userData.clusterId = cluster.id;
        axes.add(line);
      }
    }
    if (!geometry) continue;
    const overlay = new THREE.Mesh(geometry, overlayMaterial(rgb));
    overlay.renderOrder = 2;
    overlay.userData.clusterId = cluster.id;
    byType[primitive.type].add(overlay);
  }
  return { group, byType, axes };
}

export function disposeObject(object) {
  object.traverse((child) => {
    if (child.geometry) child.geometry.dispose();
    if (child.material) {
      for (const material of [].concat(child.material)) material.dispose();
    }
  });
}
