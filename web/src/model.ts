// Edits of a tread-route document as the page makes them: the points of a path (quintic
// waypoints [x, y, heading], Bezier control points and smoothed points [x, y]) in file units.
// Unit-tested in test/model.test.ts.
import { mirroredControl, twinControl } from "./geometry.js";

export type Point = number[];

export interface PathDoc {
  name: string;
  builder: "quintic" | "bezier" | "smoothed";
  waypoints?: Point[];
  control_points?: Point[];
  points?: Point[];
  tangent_scales?: number[];
  tangent_lengths?: number[];
  reversed?: boolean;
  [key: string]: unknown;
}

export interface RouteDoc {
  format: string;
  version: number;
  units?: { length?: "m" | "in"; angle?: "rad" | "deg" };
  paths: PathDoc[];
  [key: string]: unknown;
}

export function pointKey(path: PathDoc): "waypoints" | "control_points" | "points" {
  return path.builder === "quintic" ? "waypoints" : path.builder === "bezier" ? "control_points" : "points";
}

export function pointsOf(path: PathDoc): Point[] {
  return path[pointKey(path)] ?? [];
}

/** For a Bezier chain (anchor, control, control, anchor, ...): whether point i is an anchor. */
export function isAnchor(path: PathDoc, i: number): boolean {
  return path.builder !== "bezier" || i % 3 === 0;
}

/** Move point i to (x, y); a Bezier anchor carries its two controls along. */
export function movePoint(path: PathDoc, i: number, x: number, y: number): void {
  const points = pointsOf(path);
  const p = points[i];
  const dx = x - p[0];
  const dy = y - p[1];
  p[0] = x;
  p[1] = y;
  if (path.builder === "bezier" && i % 3 === 0) {
    for (const j of [i - 1, i + 1]) {
      if (j >= 0 && j < points.length) {
        points[j][0] += dx;
        points[j][1] += dy;
      }
    }
  }
}

/** Move Bezier control i to (x, y). smooth: the control on the other side of its anchor turns
 * with it (same length, opposite direction: a smooth joint, as PathPlanner and path.jerryio keep
 * one); otherwise it moves alone (a corner). */
export function moveControl(path: PathDoc, i: number, x: number, y: number, smooth: boolean): void {
  const points = pointsOf(path);
  points[i][0] = x;
  points[i][1] = y;
  const twin = smooth ? twinControl(i, points.length) : null;
  if (!twin) return;
  const a = points[twin.anchor];
  const t = points[twin.twin];
  const placed = mirroredControl([a[0], a[1]], [x, y], [t[0], t[1]]);
  if (placed) {
    t[0] = placed[0];
    t[1] = placed[1];
  }
}

/** WPILib's tangent scale, tread's default where a quintic path gives none (core's kDefaultTangentScale). */
export const DEFAULT_TANGENT_SCALE = 1.2;

/** Waypoint i's tangent scale (tangent_scales, or the default). */
export function tangentScaleOf(path: PathDoc, i: number): number {
  return path.tangent_scales?.[i] ?? DEFAULT_TANGENT_SCALE;
}

/** Set waypoint i's tangent scale; the others keep theirs (the default filled in). A path that
 * gives tangent_lengths instead (interior "wpilib") cannot take one: false. */
export function setTangentScale(path: PathDoc, i: number, value: number): boolean {
  if (path.builder !== "quintic" || Array.isArray(path.tangent_lengths) || !(value > 0)) return false;
  const scales = path.tangent_scales ?? pointsOf(path).map(() => DEFAULT_TANGENT_SCALE);
  scales[i] = value;
  path.tangent_scales = scales;
  return true;
}

/** |dr/du| of quintic waypoint j's tangent on the segment after it (side 1) or before it (-1), in
 * the core's terms: tangent scale times that segment's chord, or the waypoint's tangent_length
 * (interior "wpilib"). null where there is no such segment. */
export function tangentMagnitude(path: PathDoc, j: number, side: 1 | -1): number | null {
  const points = pointsOf(path);
  const k = side > 0 ? j : j - 1;
  if (path.builder !== "quintic" || k < 0 || k + 1 >= points.length) return null;
  if (Array.isArray(path.tangent_lengths)) return path.tangent_lengths[j] ?? null;
  return tangentScaleOf(path, j) * Math.hypot(points[k + 1][0] - points[k][0], points[k + 1][1] - points[k][1]);
}

/** Give waypoint j the tangent magnitude `magnitude` on the segment at side: its tangent scale
 * (magnitude over the chord, to 0.001) or its tangent_length (to 0.001). False when it cannot. */
export function setTangentMagnitude(path: PathDoc, j: number, side: 1 | -1, magnitude: number): boolean {
  const points = pointsOf(path);
  const k = side > 0 ? j : j - 1;
  if (path.builder !== "quintic" || k < 0 || k + 1 >= points.length || !(magnitude > 0)) return false;
  const round = (v: number) => Math.max(0.001, Math.round(v * 1000) / 1000);
  if (Array.isArray(path.tangent_lengths)) {
    path.tangent_lengths[j] = round(magnitude);
    return true;
  }
  const chord = Math.hypot(points[k + 1][0] - points[k][0], points[k + 1][1] - points[k][1]);
  return chord > 0 && setTangentScale(path, j, round(magnitude / chord));
}

/** Set waypoint i's heading (file angle unit); quintic only. */
export function setHeading(path: PathDoc, i: number, heading: number): void {
  if (path.builder === "quintic") pointsOf(path)[i][2] = heading;
}

function perWaypoint(path: PathDoc, edit: (list: number[]) => void): void {
  for (const key of ["tangent_scales", "tangent_lengths"] as const) {
    const list = path[key];
    if (Array.isArray(list)) edit(list);
  }
}

/** Insert a point (or, on a Bezier chain, a segment's anchor with its two controls) after index
 * `after` at (x, y). Returns the new point's index. heading: the new quintic waypoint's heading. */
export function insertPoint(path: PathDoc, after: number, x: number, y: number, heading = 0): number {
  const points = pointsOf(path);
  if (path.builder === "bezier") {
    // after: an anchor index; the new anchor goes into the segment that starts there.
    const anchor = Math.min(Math.floor(after / 3) * 3, Math.max(0, points.length - 4));
    const a = points[anchor];
    const b = points[anchor + 3] ?? a;
    const dx = (b[0] - a[0]) / 6;
    const dy = (b[1] - a[1]) / 6;
    points.splice(anchor + 2, 0, [x - dx, y - dy], [x, y], [x + dx, y + dy]);
    return anchor + 3;
  }
  const point = path.builder === "quintic" ? [x, y, heading] : [x, y];
  points.splice(after + 1, 0, point);
  perWaypoint(path, (list) => list.splice(after + 1, 0, list[Math.min(after, list.length - 1)] ?? DEFAULT_TANGENT_SCALE));
  return after + 1;
}

/** Append a point at the end (a Bezier chain gets a new segment). Returns its index. */
export function appendPoint(path: PathDoc, x: number, y: number, heading = 0): number {
  const points = pointsOf(path);
  if (path.builder === "bezier") {
    const last = points[points.length - 1];
    points.push([last[0] + (x - last[0]) / 3, last[1] + (y - last[1]) / 3],
                [last[0] + (2 * (x - last[0])) / 3, last[1] + (2 * (y - last[1])) / 3], [x, y]);
    return points.length - 1;
  }
  points.push(path.builder === "quintic" ? [x, y, heading] : [x, y]);
  perWaypoint(path, (list) => list.push(list[list.length - 1] ?? DEFAULT_TANGENT_SCALE));
  return points.length - 1;
}

/** Delete point i (a Bezier anchor with its controls). False when the path would have fewer than
 * two waypoints (or one Bezier segment) left. */
export function deletePoint(path: PathDoc, i: number): boolean {
  const points = pointsOf(path);
  if (path.builder === "bezier") {
    if (i % 3 !== 0 || points.length <= 4) return false;
    const start = i === 0 ? 0 : i === points.length - 1 ? i - 2 : i - 1;
    points.splice(start, 3);
    return true;
  }
  if (points.length <= 2) return false;
  points.splice(i, 1);
  perWaypoint(path, (list) => list.splice(i, 1));
  return true;
}

/** The index of the segment (between points i and i + 1 of the anchor polyline) to insert into
 * nearest to (x, y), and its distance. */
export function nearestSegment(path: PathDoc, x: number, y: number): { after: number; distance: number } {
  const points = pointsOf(path);
  const step = path.builder === "bezier" ? 3 : 1;
  let best = { after: 0, distance: Infinity };
  for (let i = 0; i + step < points.length; i += step) {
    const a = points[i];
    const b = points[i + step];
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const len2 = dx * dx + dy * dy;
    const t = len2 > 0 ? Math.min(1, Math.max(0, ((x - a[0]) * dx + (y - a[1]) * dy) / len2)) : 0;
    const d = Math.hypot(x - a[0] - t * dx, y - a[1] - t * dy);
    if (d < best.distance) best = { after: i, distance: d };
  }
  return best;
}

export interface VelocityZone {
  start: number;
  end: number;
  max_velocity: number;
}

function pathConstraints(path: PathDoc): Record<string, unknown> {
  if (typeof path.constraints !== "object" || path.constraints === null) path.constraints = {};
  return path.constraints as Record<string, unknown>;
}

/** The path's velocity zones (file units), [] without any. */
export function zonesOf(path: PathDoc): VelocityZone[] {
  const constraints = path.constraints as { velocity_zones?: VelocityZone[] } | undefined;
  return constraints?.velocity_zones ?? [];
}

/** Add a zone over arc lengths a..b (either order, clamped at 0) with speed limit maxVelocity.
 * Returns its index, or -1 for an empty range. */
export function addZone(path: PathDoc, a: number, b: number, maxVelocity: number): number {
  const start = Math.max(0, Math.min(a, b));
  const end = Math.max(a, b);
  if (!(end > start)) return -1;
  const constraints = pathConstraints(path);
  const zones = (constraints.velocity_zones as VelocityZone[] | undefined) ?? [];
  zones.push({ start, end, max_velocity: maxVelocity });
  constraints.velocity_zones = zones;
  return zones.length - 1;
}

/** Remove zone i; the constraints entry goes when it is left empty. */
export function removeZone(path: PathDoc, i: number): void {
  const constraints = pathConstraints(path);
  const zones = constraints.velocity_zones as VelocityZone[] | undefined;
  if (!zones) return;
  zones.splice(i, 1);
  if (zones.length === 0) delete constraints.velocity_zones;
  if (Object.keys(constraints).length === 0) delete path.constraints;
}

/** The speed limit a new zone gets: half the path's (or the route's) max_velocity. */
export function defaultZoneSpeed(route: RouteDoc, path: PathDoc): number {
  const own = (path.constraints as { max_velocity?: number } | undefined)?.max_velocity;
  const shared = (route.constraints as { max_velocity?: number } | undefined)?.max_velocity;
  const limit = own ?? shared ?? 1;
  return Math.round((limit / 2) * 1000) / 1000;
}

// --- event markers (docs/formats.md, "Event markers") ------------------------------------------

export type MarkerAnchor = "s" | "t" | "before_end_s" | "before_end_t";
export const MARKER_ANCHORS: MarkerAnchor[] = ["s", "t", "before_end_s", "before_end_t"];

export interface MarkerDoc {
  name: string;
  s?: number;
  t?: number;
  before_end_s?: number;
  before_end_t?: number;
}

/** Where a marker sits on a plan: arc length (file unit) and time (s), as the server resolved it. */
export interface PlanPlace {
  s: number;
  t: number;
}

/** The path's markers, [] without any. */
export function markersOf(path: PathDoc): MarkerDoc[] {
  return Array.isArray(path.markers) ? (path.markers as MarkerDoc[]) : [];
}

/** The one anchor field a marker gives ("s" when it gives none yet). */
export function anchorOf(marker: MarkerDoc): MarkerAnchor {
  return MARKER_ANCHORS.find((a) => typeof marker[a] === "number") ?? "s";
}

/** A marker name not used on the path yet: base, then base2, base3, ... */
export function uniqueMarkerName(path: PathDoc, base = "marker"): string {
  const names = new Set(markersOf(path).map((m) => m.name));
  if (!names.has(base)) return base;
  let n = 2;
  while (names.has(`${base}${n}`)) n++;
  return `${base}${n}`;
}

/** The anchor value that puts a marker at `place` on a plan of `length` and `duration`. */
export function anchorValue(anchor: MarkerAnchor, place: PlanPlace, length: number, duration: number): number {
  const value = anchor === "s" ? place.s : anchor === "t" ? place.t
    : anchor === "before_end_s" ? length - place.s : duration - place.t;
  return Math.max(0, value);
}

/** Add a marker named name at arc length s (anchored by distance). Returns its index. */
export function addMarker(path: PathDoc, name: string, s: number): number {
  const markers = markersOf(path);
  markers.push({ name, s: Math.max(0, s) });
  path.markers = markers;
  return markers.length - 1;
}

/** Give marker i the anchor `anchor` with value (the others removed). */
export function setMarkerAnchor(path: PathDoc, i: number, anchor: MarkerAnchor, value: number): void {
  const marker = markersOf(path)[i];
  for (const a of MARKER_ANCHORS) delete marker[a];
  marker[anchor] = Math.max(0, value);
}

/** Remove marker i; the markers entry goes when it is left empty. */
export function removeMarker(path: PathDoc, i: number): void {
  const markers = markersOf(path);
  markers.splice(i, 1);
  if (markers.length === 0) delete path.markers;
}
