// Page geometry: fields, unit conversion, the view transform, heading handles, snapping.
// Pure functions, unit-tested in test/geometry.test.ts. No planning here: the server plans.

export type LengthUnit = "m" | "in";
export type AngleUnit = "rad" | "deg";

export const METERS_PER: Record<LengthUnit, number> = { m: 1, in: 0.0254 };

/** A length in `from` units expressed in `to` units. */
export function convertLength(value: number, from: LengthUnit, to: LengthUnit): number {
  return (value * METERS_PER[from]) / METERS_PER[to];
}

/** An angle in the route's unit, in radians. */
export function toRadians(value: number, unit: AngleUnit): number {
  return unit === "deg" ? (value * Math.PI) / 180 : value;
}

/** Radians in the route's unit. */
export function fromRadians(value: number, unit: AngleUnit): number {
  return unit === "deg" ? (value * 180) / Math.PI : value;
}

/** An angle wrapped to (-pi, pi]. */
export function wrapAngle(a: number): number {
  let w = a % (2 * Math.PI);
  if (w <= -Math.PI) w += 2 * Math.PI;
  if (w > Math.PI) w -= 2 * Math.PI;
  return w;
}

export interface FieldSpec {
  name: string;
  /** Field bounds in meters: [xmin, ymin, xmax, ymax]. */
  bounds: [number, number, number, number];
  /** Tile size in meters (0: no tiles). */
  tile: number;
}

const VEX_HALF = 72 * 0.0254; // 12 ft square, centred on the origin
export const FIELDS: Record<string, FieldSpec> = {
  vex: { name: "VEX (12 ft, tiles)", bounds: [-VEX_HALF, -VEX_HALF, VEX_HALF, VEX_HALF], tile: 24 * 0.0254 },
  frc: { name: "FRC (16.54 m x 8.07 m)", bounds: [0, 0, 16.54, 8.07], tile: 0 },
};

/** The field a route is drawn on by default: VEX for inches or points inside the VEX square
 * with some negative coordinate, FRC otherwise. points are in meters. */
export function defaultField(unit: LengthUnit, points: [number, number][]): string {
  if (unit === "in") return "vex";
  const inside = points.every(([x, y]) => Math.abs(x) <= VEX_HALF && Math.abs(y) <= VEX_HALF);
  const negative = points.some(([x, y]) => x < 0 || y < 0);
  return inside && negative ? "vex" : "frc";
}

/** Field bounds in route units. */
export function fieldBounds(field: FieldSpec, unit: LengthUnit): [number, number, number, number] {
  const k = 1 / METERS_PER[unit];
  return [field.bounds[0] * k, field.bounds[1] * k, field.bounds[2] * k, field.bounds[3] * k];
}

/** World (route units, y up) to screen (CSS pixels, y down): screen = offset + scale * (x, -y).
 * For the other alliance's view, mirror reflects x about the field's centre line and flip turns
 * the field half a turn about its centre (both: a reflection of y). */
export interface View {
  scale: number;
  offsetX: number;
  offsetY: number;
  mirror: boolean;
  flip?: boolean;
  centerX: number;
  centerY?: number;
}

function reflected(view: View): [boolean, boolean] {
  const flip = view.flip === true;
  return [view.mirror !== flip, flip];
}

/** The screen angle (rad, clockwise from +x since screen y points down) of a world heading. */
export function screenAngle(view: View, heading: number): number {
  const [rx, ry] = reflected(view);
  return Math.atan2(-Math.sin(heading) * (ry ? -1 : 1), Math.cos(heading) * (rx ? -1 : 1));
}

export function fitView(bounds: [number, number, number, number], width: number, height: number, margin = 20): View {
  const [x0, y0, x1, y1] = bounds;
  const scale = Math.min((width - 2 * margin) / (x1 - x0), (height - 2 * margin) / (y1 - y0));
  const offsetX = width / 2 - (scale * (x0 + x1)) / 2;
  const offsetY = height / 2 + (scale * (y0 + y1)) / 2;
  return { scale, offsetX, offsetY, mirror: false, flip: false, centerX: (x0 + x1) / 2, centerY: (y0 + y1) / 2 };
}

export function toScreen(view: View, x: number, y: number): [number, number] {
  const [rx, ry] = reflected(view);
  const wx = rx ? 2 * view.centerX - x : x;
  const wy = ry ? 2 * (view.centerY ?? 0) - y : y;
  return [view.offsetX + view.scale * wx, view.offsetY - view.scale * wy];
}

export function toWorld(view: View, sx: number, sy: number): [number, number] {
  const [rx, ry] = reflected(view);
  const wx = (sx - view.offsetX) / view.scale;
  const wy = (view.offsetY - sy) / view.scale;
  return [rx ? 2 * view.centerX - wx : wx, ry ? 2 * (view.centerY ?? 0) - wy : wy];
}

/** Zoom by factor about the screen point (sx, sy), which stays where it is. */
export function zoomAt(view: View, factor: number, sx: number, sy: number): View {
  const scale = Math.min(Math.max(view.scale * factor, 1e-3), 1e6);
  const k = scale / view.scale;
  return { ...view, scale, offsetX: sx - k * (sx - view.offsetX), offsetY: sy - k * (sy - view.offsetY) };
}

export function pan(view: View, dx: number, dy: number): View {
  return { ...view, offsetX: view.offsetX + dx, offsetY: view.offsetY + dy };
}

/** Where a waypoint's heading handle is drawn: length (route units) along heading (rad). */
export function handlePosition(x: number, y: number, heading: number, length: number): [number, number] {
  return [x + length * Math.cos(heading), y + length * Math.sin(heading)];
}

/** The heading (rad, wrapped) a handle dragged to (hx, hy) gives the waypoint at (x, y); null when
 * the handle sits on the waypoint (no direction). */
export function headingFromHandle(x: number, y: number, hx: number, hy: number): number | null {
  const dx = hx - x;
  const dy = hy - y;
  if (Math.hypot(dx, dy) < 1e-12) return null;
  return Math.atan2(dy, dx);
}

/** value rounded to the nearest multiple of step (step <= 0: unchanged). */
export function snap(value: number, step: number): number {
  if (!(step > 0)) return value;
  const snapped = Math.round(value / step) * step;
  return Math.abs(snapped) < 1e-12 ? 0 : snapped;
}

/** A heading (rad) snapped to the nearest multiple of stepDegrees, wrapped to (-pi, pi]. */
export function snapHeading(heading: number, stepDegrees: number): number {
  return wrapAngle(snap(heading, (stepDegrees * Math.PI) / 180));
}

/** Grid spacing for snapping, in route units: 1 in / 2 in on VEX-scale inches, 0.05 m in meters. */
export function gridStep(unit: LengthUnit): number {
  return unit === "in" ? 1 : 0.05;
}

/** Distance from point p to segment ab, and the parameter of the closest point on it. */
export function distanceToSegment(p: [number, number], a: [number, number], b: [number, number]): { distance: number; t: number } {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.min(1, Math.max(0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2)) : 0;
  return { distance: Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy), t };
}

/** Colour of a curvature (1/route unit) relative to maxAbs: blue straight to red tight. */
export function curvatureColor(curvature: number, maxAbs: number): string {
  const f = maxAbs > 0 ? Math.min(1, Math.abs(curvature) / maxAbs) : 0;
  const r = Math.round(40 + 215 * f);
  const g = Math.round(120 + 60 * (1 - Math.abs(2 * f - 1)) - 60 * f);
  const b = Math.round(230 * (1 - f) + 20);
  return `rgb(${r},${g},${b})`;
}

/** The median of values (NaN for none). */
export function median(values: number[]): number {
  if (values.length === 0) return NaN;
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid] : (sorted[mid - 1] + sorted[mid]) / 2;
}

/** Where a Bezier anchor's other control goes when one is dragged to `dragged`, the way
 * PathPlanner and path.jerryio keep a smooth joint: on the line from `dragged` through the anchor,
 * on the far side, at the other control's own distance from the anchor (its length is kept, its
 * direction follows). null when `dragged` sits on the anchor (no direction to follow). */
export function mirroredControl(anchor: [number, number], dragged: [number, number],
                                other: [number, number]): [number, number] | null {
  const dx = dragged[0] - anchor[0];
  const dy = dragged[1] - anchor[1];
  const length = Math.hypot(dx, dy);
  if (length < 1e-12) return null;
  const keep = Math.hypot(other[0] - anchor[0], other[1] - anchor[1]);
  return [anchor[0] - (dx / length) * keep, anchor[1] - (dy / length) * keep];
}

/** The handles of a Bezier chain (anchor, control, control, anchor, ...) as PathPlanner draws
 * them: for each control point, the segment from its anchor to it, as [control, anchor] indices. */
export function bezierHandles(count: number): [number, number][] {
  const handles: [number, number][] = [];
  for (let i = 0; i < count; i++) {
    if (i % 3 === 1) handles.push([i, i - 1]);
    else if (i % 3 === 2 && i + 1 < count) handles.push([i, i + 1]);
  }
  return handles;
}

/** The index of the control on the other side of the anchor from control i in a chain of count
 * points, and that anchor's index; null for an anchor or an end control (no twin). */
export function twinControl(i: number, count: number): { twin: number; anchor: number } | null {
  if (i % 3 === 1 && i - 2 >= 0) return { twin: i - 2, anchor: i - 1 };
  if (i % 3 === 2 && i + 2 < count) return { twin: i + 2, anchor: i + 1 };
  return null;
}

/** ys at x by linear interpolation over increasing xs (clamped at the ends): a read-out of the
 * server's samples, e.g. the planned time at an arc length. NaN for no samples. */
export function interpolate(xs: number[], ys: number[], x: number): number {
  const n = Math.min(xs.length, ys.length);
  if (n === 0) return NaN;
  if (x <= xs[0]) return ys[0];
  if (x >= xs[n - 1]) return ys[n - 1];
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (xs[mid] <= x) lo = mid;
    else hi = mid;
  }
  const span = xs[hi] - xs[lo];
  return span > 0 ? ys[lo] + ((ys[hi] - ys[lo]) * (x - xs[lo])) / span : ys[lo];
}

/** Where a quintic waypoint's tangent is drawn the way PathPlanner draws a waypoint's control
 * points: the first control point of the quintic Bezier of the segment after (side 1) or before
 * (side -1) the waypoint, at magnitude / 5 along the heading (a degree-5 Bezier's end derivative
 * is 5 times its first leg). magnitude: |dr/du| of that segment at the waypoint (route units). */
export function tangentControl(x: number, y: number, heading: number, magnitude: number, side: 1 | -1): [number, number] {
  const d = (side * magnitude) / 5;
  return [x + d * Math.cos(heading), y + d * Math.sin(heading)];
}

/** The heading (rad) and tangent magnitude a tangent control dragged to (cx, cy) gives the
 * waypoint at (x, y); the inverse of tangentControl. null on the waypoint (no direction). */
export function tangentFromControl(x: number, y: number, cx: number, cy: number,
                                   side: 1 | -1): { heading: number; magnitude: number } | null {
  const dx = (cx - x) * side;
  const dy = (cy - y) * side;
  const length = Math.hypot(dx, dy);
  if (length < 1e-12) return null;
  return { heading: Math.atan2(dy, dx), magnitude: 5 * length };
}
