// The editor page: a field canvas to edit a route's paths, plots of the plan, simulate, save,
// import. Every plan, simulation, validation and import is the server's (tread's core); the page
// edits the document and draws what comes back.
import uPlot from "uplot";
import uplotCss from "uplot/dist/uPlot.min.css";
import { api, ApiError, PlanResult, PlannedPath, SimResult } from "./api.js";
import {
  AngleUnit, FIELDS, LengthUnit, View, bezierHandles, curvatureColor, defaultField, fieldBounds, fitView, fromRadians,
  gridStep, handlePosition, headingFromHandle, interpolate, pan, screenAngle, snap, snapHeading, tangentControl,
  tangentFromControl, toRadians, toScreen, toWorld, zoomAt, METERS_PER,
} from "./geometry.js";
import {
  MARKER_ANCHORS, MarkerAnchor, PathDoc, RouteDoc, addMarker, addZone, anchorOf, anchorValue, appendPoint,
  defaultZoneSpeed, deletePoint, insertPoint, isAnchor, markersOf, moveControl, movePoint, nearestSegment, pointsOf,
  removeMarker, removeZone, setHeading, setMarkerAnchor, setTangentMagnitude, setTangentScale, tangentMagnitude,
  tangentScaleOf, uniqueMarkerName, zonesOf,
} from "./model.js";
import { StepContext } from "./routine.js";
import { RoutinePanel } from "./routine_panel.js";
import { UndoStack } from "./undo.js";

const LIMIT_COLORS: Record<string, string> = {
  "": "#888888",
  max_velocity: "#1f77b4",
  max_acceleration: "#2ca02c",
  max_deceleration: "#d62728",
  max_centripetal_acceleration: "#9467bd",
  max_angular_velocity: "#8c564b",
  max_wheel_speed: "#e377c2",
  max_wheel_acceleration: "#bcbd22",
  velocity_zone: "#17becf",
};
const LIMITS = Object.keys(LIMIT_COLORS);
const POINT_RADIUS = 7; // px
const HANDLE_PX = 40; // heading handle length, px
const MARKER_PX = 7; // half the size of an event marker's diamond, px

interface Drag {
  kind: "point" | "handle" | "tangent" | "pan" | "zone" | "marker" | "target";
  /** tangent: the side of the waypoint its control is on (1 after, -1 before). */
  side?: 1 | -1;
  zoneStart?: number;
  zoneEnd?: number;
  /** marker: the arc length it is dragged to (index: the marker, -1 for a new one). */
  markerS?: number;
  index: number;
  lastX: number;
  lastY: number;
  moved: boolean;
}

interface Timing {
  edit: number;
  drawn: number;
}

declare global {
  interface Window {
    tread: { timings: Timing[]; planCount: number; state: () => unknown };
  }
}

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

class Editor {
  doc!: RouteDoc;
  undo!: UndoStack;
  file = "route.json";
  version: string | null = null;
  selectedPath = 0;
  selectedPoint: number | null = null;
  field = "vex";
  view!: View;
  snapping = true;
  plan: PlanResult | null = null;
  planError: string | null = null;
  planErrorWaypoint: number | null = null;
  planErrorStep: number | null = null;
  sim: SimResult | null = null;
  simTime = 0;
  drag: Drag | null = null;
  editSeq = 0;
  editTimes = new Map<number, number>();
  planning = false;
  planQueued = false;
  plotTime: uPlot | null = null;
  plotDistance: uPlot | null = null;
  plotUnit = "";
  canvas = $<HTMLCanvasElement>("field");
  timings: Timing[] = [];
  animation = 0;
  routine!: RoutinePanel;

  get lengthUnit(): LengthUnit {
    return this.doc.units?.length ?? "m";
  }

  get angleUnit(): AngleUnit {
    return this.doc.units?.angle ?? "rad";
  }

  get path(): PathDoc {
    return this.doc.paths[Math.min(this.selectedPath, this.doc.paths.length - 1)];
  }

  async start(): Promise<void> {
    const style = document.createElement("style");
    style.textContent = uplotCss;
    document.head.appendChild(style);
    const info = await api.route();
    this.file = info.file;
    this.version = info.version;
    $<HTMLInputElement>("file-name").value = info.file;
    this.routine = new RoutinePanel(this);
    this.load(info.document, true);
    this.bind();
    window.tread = { timings: this.timings, planCount: 0, state: () => this.state() };
  }

  state() {
    return { document: this.doc, selectedPath: this.selectedPath, selectedPoint: this.selectedPoint,
             view: this.view, field: this.field, plan: this.plan, sim: this.sim, file: this.file };
  }

  load(doc: RouteDoc, fresh: boolean): void {
    this.doc = doc;
    this.undo = new UndoStack(JSON.stringify(doc));
    this.selectedPath = 0;
    this.selectedPoint = null;
    this.sim = null;
    if (fresh || !this.view) {
      const meters = doc.paths.flatMap((p) => pointsOf(p).map((q) => [q[0] * METERS_PER[this.lengthUnit],
        q[1] * METERS_PER[this.lengthUnit]] as [number, number]));
      this.field = defaultField(this.lengthUnit, meters);
      $<HTMLSelectElement>("field-select").value = this.field;
    }
    this.fit();
    this.refreshPathList();
    this.changed();
  }

  fit(): void {
    const rect = this.canvas.getBoundingClientRect();
    const mirror = this.view?.mirror ?? false;
    const flip = this.view?.flip ?? false;
    this.view = { ...fitView(fieldBounds(FIELDS[this.field], this.lengthUnit), rect.width, rect.height), mirror, flip };
    this.draw();
  }

  refreshPathList(): void {
    const select = $<HTMLSelectElement>("path-select");
    select.innerHTML = "";
    this.doc.paths.forEach((p, i) => {
      const option = document.createElement("option");
      option.value = String(i);
      option.textContent = `${p.name} (${p.builder})`;
      select.appendChild(option);
    });
    select.value = String(this.selectedPath);
  }

  /** The document changed: redraw now, plan soon. */
  changed(): void {
    document.body.dataset.planned = "no"; // until the plan of this edit is drawn (tests wait on it)
    this.refreshPathPanel();
    this.editSeq += 1;
    this.editTimes.set(this.editSeq, performance.now());
    this.sim = null;
    this.draw();
    this.requestPlan();
  }

  requestPlan(): void {
    if (this.planning) {
      this.planQueued = true;
      return;
    }
    this.planning = true;
    this.planQueued = false;
    const seq = this.editSeq;
    const sent = JSON.parse(JSON.stringify(this.doc)) as RouteDoc;
    api.plan(sent).then((result) => {
      this.plan = result;
      this.planError = null;
      this.planErrorStep = null;
    }, (error: unknown) => {
      this.plan = null;
      this.planError = error instanceof ApiError ? error.body.error : String(error);
      this.planErrorWaypoint = error instanceof ApiError ? (error.body.waypoint ?? null) : null;
      this.planErrorStep = error instanceof ApiError ? (error.body.step ?? null) : null;
    }).finally(() => {
      this.planning = false;
      this.showPlan();
      this.draw();
      const edited = this.editTimes.get(seq);
      requestAnimationFrame(() => {
        if (edited !== undefined) this.timings.push({ edit: edited, drawn: performance.now() });
        for (const key of [...this.editTimes.keys()]) if (key <= seq) this.editTimes.delete(key);
        window.tread.planCount += 1;
        document.body.dataset.planSeq = String(seq);
        document.body.dataset.planned = this.editSeq === seq && !this.planQueued ? "yes" : "no";
      });
      if (this.planQueued || seq !== this.editSeq) this.requestPlan();
    });
  }

  selectedPlan(): PlannedPath | undefined {
    return this.plan?.paths[this.selectedPath];
  }

  showPlan(): void {
    const entry = this.selectedPlan();
    const errors: string[] = [];
    if (this.planError) errors.push(this.planError);
    for (const p of this.plan?.paths ?? []) if (p.error) errors.push(p.error);
    $("errors").textContent = errors.join("\n");
    this.routine.markError(this.planErrorStep);
    this.showMarkerPlaces();
    $("errors").hidden = errors.length === 0;
    const unit = this.lengthUnit;
    if (entry && entry.duration !== undefined) {
      $("duration").textContent = `${entry.duration.toFixed(3)} s`;
      $("length").textContent = `${entry.length!.toFixed(unit === "in" ? 1 : 3)} ${unit}`;
      const total = (this.plan?.paths ?? []).reduce((sum, p) => sum + (p.duration ?? 0), 0);
      $("total").textContent = `${total.toFixed(3)} s`;
      this.drawPlots(entry);
    } else {
      $("duration").textContent = "infeasible";
      $("length").textContent = "-";
      $("total").textContent = "-";
    }
    const counts = new Map<string, number>();
    for (const b of entry?.samples?.binding ?? []) counts.set(b, (counts.get(b) ?? 0) + 1);
    const n = entry?.samples?.binding.length ?? 0;
    $("binding").innerHTML = LIMITS.filter((l) => counts.has(l)).map((l) =>
      `<span class="chip" style="border-color:${LIMIT_COLORS[l]}">${l || "no limit at 98%"}: ` +
      `${Math.round((100 * counts.get(l)!) / n)}%</span>`).join(" ");
  }

  drawPlots(entry: PlannedPath): void {
    const s = entry.samples!;
    const unit = this.lengthUnit;
    const width = Math.max(260, $("plots").clientWidth - 10);
    const timeData: uPlot.AlignedData = [s.t, s.velocity, s.acceleration];
    const byLimit = LIMITS.map((limit) => s.velocity.map((v, i) => {
      const here = s.binding[i] === limit;
      const next = s.binding[i + 1] === limit;
      const prev = s.binding[i - 1] === limit;
      return here || next || prev ? v : null;
    }));
    const distanceData = [s.s, ...byLimit] as uPlot.AlignedData;
    if (this.plotUnit !== unit) { // new axis labels: build the plots again
      this.plotTime?.destroy();
      this.plotDistance?.destroy();
      this.plotTime = this.plotDistance = null;
      this.plotUnit = unit;
    }
    if (!this.plotTime) {
      this.plotTime = new uPlot({
        width, height: 190, title: "velocity and acceleration against time",
        scales: { x: { time: false } },
        axes: [{ label: "t (s)" }, { label: `${unit}/s, ${unit}/s²` }],
        series: [{ label: "t" }, { label: "velocity", stroke: "#1f77b4", width: 2 },
                 { label: "acceleration", stroke: "#ff7f0e" }],
      }, timeData, $("plot-time"));
      this.plotDistance = new uPlot({
        width, height: 190, title: "velocity against distance, coloured by the limit that binds",
        scales: { x: { time: false } },
        axes: [{ label: `s (${unit})` }, { label: `${unit}/s` }],
        legend: { show: false }, // the chips above name the colours
        series: [{ label: "s" }, ...LIMITS.map((l) => ({ label: l || "none", stroke: LIMIT_COLORS[l], width: 2 }))],
      }, distanceData, $("plot-distance"));
    } else {
      this.plotTime.setData(timeData);
      this.plotDistance!.setData(distanceData);
    }
  }

  // --- drawing --------------------------------------------------------------------------------
  draw(): void {
    const canvas = this.canvas;
    const rect = canvas.getBoundingClientRect();
    const ratio = window.devicePixelRatio || 1;
    if (canvas.width !== Math.round(rect.width * ratio)) {
      canvas.width = Math.round(rect.width * ratio);
      canvas.height = Math.round(rect.height * ratio);
    }
    const g = canvas.getContext("2d")!;
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.fillStyle = "#2b2b2b";
    g.fillRect(0, 0, rect.width, rect.height);
    this.drawField(g);
    this.plan?.paths.forEach((p, i) => this.drawGeometry(g, p, i === this.selectedPath));
    this.drawZones(g);
    this.drawPoints(g);
    this.drawMarkers(g);
    this.routine.drawTargets(g, this.view);
    this.drawSim(g);
  }

  /** Screen point of arc length s (route units) on the selected path's drawn samples. */
  screenAtDistance(s: number): [number, number] | null {
    const geometry = this.selectedPlan()?.geometry;
    if (!geometry || geometry.s.length === 0) return null;
    return toScreen(this.view, interpolate(geometry.s, geometry.x, s), interpolate(geometry.s, geometry.y, s));
  }

  /** Where the server resolved each marker of the selected path (arc length), the one dragged
   * where the mouse has it. Indexed as the path's markers; null where the plan has none. */
  markerPlaces(): (number | null)[] {
    const resolved = this.selectedPlan()?.markers ?? [];
    const places: (number | null)[] = markersOf(this.path).map((_, i) => resolved[i]?.s ?? null);
    const drag = this.drag;
    if (drag?.kind === "marker") {
      if (drag.index < 0) places.push(drag.markerS!);
      else places[drag.index] = drag.markerS!;
    }
    return places;
  }

  /** The selected path's event markers: diamonds on the path with their names. */
  drawMarkers(g: CanvasRenderingContext2D): void {
    const markers = markersOf(this.path);
    g.font = "12px system-ui, sans-serif";
    g.lineWidth = 1.5;
    this.markerPlaces().forEach((s, i) => {
      const at = s === null ? null : this.screenAtDistance(s);
      if (!at) return;
      const [x, y] = at;
      g.fillStyle = "#e040fb";
      g.strokeStyle = "#000000";
      g.beginPath();
      g.moveTo(x, y - MARKER_PX);
      g.lineTo(x + MARKER_PX, y);
      g.lineTo(x, y + MARKER_PX);
      g.lineTo(x - MARKER_PX, y);
      g.closePath();
      g.fill();
      g.stroke();
      const name = markers[i]?.name ?? uniqueMarkerName(this.path);
      g.fillStyle = "#ffffff";
      g.strokeStyle = "#000000";
      g.lineWidth = 3;
      g.strokeText(name, x + MARKER_PX + 3, y - MARKER_PX);
      g.fillText(name, x + MARKER_PX + 3, y - MARKER_PX);
      g.lineWidth = 1.5;
    });
  }

  /** The end of a velocity zone of the selected path under a screen point: the zone, the arc
   * length of the end grabbed and of the one that stays. */
  hitZoneEnd(sx: number, sy: number): { zone: number; grabbed: number; fixed: number } | null {
    const zones = zonesOf(this.path);
    for (let z = zones.length - 1; z >= 0; z--) {
      for (const [grabbed, fixed] of [[zones[z].end, zones[z].start], [zones[z].start, zones[z].end]]) {
        const at = this.screenAtDistance(grabbed);
        if (at && Math.hypot(at[0] - sx, at[1] - sy) <= 8) return { zone: z, grabbed, fixed };
      }
    }
    return null;
  }

  /** The marker whose diamond is under a screen point, or -1. */
  hitMarker(sx: number, sy: number): number {
    const places = this.markerPlaces();
    for (let i = places.length - 1; i >= 0; i--) {
      const at = places[i] === null ? null : this.screenAtDistance(places[i]!);
      if (at && Math.abs(at[0] - sx) + Math.abs(at[1] - sy) <= MARKER_PX + 2) return i;
    }
    return -1;
  }

  /** The planned time (s) at arc length s of the selected path: a read-out of the plan's samples. */
  timeAtDistance(s: number): number {
    const samples = this.selectedPlan()?.samples;
    if (!samples) return 0;
    return interpolate(samples.s.map(Math.abs), samples.t, s);
  }

  /** Put marker i (or a new one, i < 0) at arc length s, keeping its anchor kind. */
  placeMarker(i: number, s: number): void {
    const entry = this.selectedPlan();
    const length = entry?.length ?? 0;
    const duration = entry?.duration ?? 0;
    const digits = this.lengthUnit === "in" ? 10 : 1000;
    const clamped = Math.min(Math.max(0, s), length);
    if (i < 0) {
      addMarker(this.path, uniqueMarkerName(this.path), Math.round(clamped * digits) / digits);
      return;
    }
    const anchor = anchorOf(markersOf(this.path)[i]);
    const value = anchorValue(anchor, { s: clamped, t: this.timeAtDistance(clamped) }, length, duration);
    const scale = anchor.endsWith("t") ? 1000 : digits;
    const bound = anchor.endsWith("t") ? duration : length;
    setMarkerAnchor(this.path, i, anchor, Math.min(bound, Math.round(value * scale) / scale));
  }

  drawField(g: CanvasRenderingContext2D): void {
    const field = FIELDS[this.field];
    const [x0, y0, x1, y1] = fieldBounds(field, this.lengthUnit);
    const [ax, ay] = toScreen(this.view, x0, y1);
    const [bx, by] = toScreen(this.view, x1, y0);
    const left = Math.min(ax, bx);
    const top = Math.min(ay, by);
    g.fillStyle = this.field === "vex" ? "#8d8d8d" : "#3d6e3d";
    g.fillRect(left, top, Math.abs(bx - ax), Math.abs(by - ay));
    if (field.tile > 0) {
      const tile = field.tile / METERS_PER[this.lengthUnit];
      g.strokeStyle = "#6f6f6f";
      g.lineWidth = 1;
      g.beginPath();
      for (let x = x0 + tile; x < x1 - 1e-9; x += tile) {
        const [sx0, sy0] = toScreen(this.view, x, y0);
        const [sx1, sy1] = toScreen(this.view, x, y1);
        g.moveTo(sx0, sy0);
        g.lineTo(sx1, sy1);
      }
      for (let y = y0 + tile; y < y1 - 1e-9; y += tile) {
        const [sx0, sy0] = toScreen(this.view, x0, y);
        const [sx1, sy1] = toScreen(this.view, x1, y);
        g.moveTo(sx0, sy0);
        g.lineTo(sx1, sy1);
      }
      g.stroke();
    } else {
      const [cx0, cy0] = toScreen(this.view, (x0 + x1) / 2, y0);
      const [cx1, cy1] = toScreen(this.view, (x0 + x1) / 2, y1);
      g.strokeStyle = "#ffffff";
      g.beginPath();
      g.moveTo(cx0, cy0);
      g.lineTo(cx1, cy1);
      g.stroke();
    }
    g.strokeStyle = "#f0f0f0";
    g.lineWidth = 3;
    g.strokeRect(left, top, Math.abs(bx - ax), Math.abs(by - ay));
  }

  drawGeometry(g: CanvasRenderingContext2D, p: PlannedPath, selected: boolean): void {
    const geometry = p.geometry;
    if (!geometry) return;
    const maxK = Math.max(1e-9, ...geometry.curvature.map(Math.abs));
    g.lineWidth = selected ? 4 : 2;
    g.globalAlpha = selected ? 1 : 0.5;
    for (let i = 0; i + 1 < geometry.x.length; i++) {
      const [ax, ay] = toScreen(this.view, geometry.x[i], geometry.y[i]);
      const [bx, by] = toScreen(this.view, geometry.x[i + 1], geometry.y[i + 1]);
      g.strokeStyle = p.error ? "#ff3030" : curvatureColor(geometry.curvature[i], maxK);
      g.beginPath();
      g.moveTo(ax, ay);
      g.lineTo(bx, by);
      g.stroke();
    }
    g.globalAlpha = 1;
  }

  /** The selected path's velocity zones (and one being dragged) over its planned geometry. */
  drawZones(g: CanvasRenderingContext2D): void {
    const geometry = this.selectedPlan()?.geometry;
    if (!geometry) return;
    const moving = this.drag?.kind === "zone" ? this.drag.index : -1; // an existing zone being resized
    const ranges = zonesOf(this.path).filter((_, z) => z !== moving).map((z) => [z.start, z.end]);
    if (this.drag?.kind === "zone") ranges.push([Math.min(this.drag.zoneStart!, this.drag.zoneEnd!),
                                                  Math.max(this.drag.zoneStart!, this.drag.zoneEnd!)]);
    g.strokeStyle = "rgba(0, 188, 212, 0.55)";
    g.lineWidth = 12;
    g.lineCap = "round";
    for (const [a, b] of ranges) {
      g.beginPath();
      let started = false;
      geometry.s.forEach((s, i) => {
        if (s < a || s > b) return;
        const [x, y] = toScreen(this.view, geometry.x[i], geometry.y[i]);
        if (started) g.lineTo(x, y);
        else g.moveTo(x, y);
        started = true;
      });
      g.stroke();
    }
    g.lineCap = "butt";
    if ($<HTMLSelectElement>("mode").value !== "zone") return;
    g.fillStyle = "#00bcd4"; // the ends a drag can grab
    g.strokeStyle = "#000000";
    g.lineWidth = 1;
    for (const [a, b] of ranges) {
      for (const s of [a, b]) {
        const at = this.screenAtDistance(s);
        if (!at) continue;
        g.beginPath();
        g.arc(at[0], at[1], 4, 0, 2 * Math.PI);
        g.fill();
        g.stroke();
      }
    }
  }

  /** The arc length (route units) of the drawn path sample nearest to a screen point, and its
   * distance in pixels (a hit test on the server's samples, not a closest-point solve). */
  nearestSample(sx: number, sy: number): { s: number; pixels: number } | null {
    const geometry = this.selectedPlan()?.geometry;
    if (!geometry) return null;
    let best = { s: 0, pixels: Infinity };
    geometry.x.forEach((x, i) => {
      const [px, py] = toScreen(this.view, x, geometry.y[i]);
      const d = Math.hypot(px - sx, py - sy);
      if (d < best.pixels) best = { s: geometry.s[i], pixels: d };
    });
    return best;
  }

  drawPoints(g: CanvasRenderingContext2D): void {
    const path = this.path;
    const points = pointsOf(path);
    const entry = this.selectedPlan();
    const bad = entry?.error ? entry.waypoint : (this.planErrorWaypoint ?? null);
    if (path.builder === "bezier") {
      g.strokeStyle = "#ffd54f";
      g.lineWidth = 1.5;
      for (const [control, anchorIndex] of bezierHandles(points.length)) {
        const anchor = points[anchorIndex];
        const [ax, ay] = toScreen(this.view, anchor[0], anchor[1]);
        const [cx, cy] = toScreen(this.view, points[control][0], points[control][1]);
        g.beginPath();
        g.moveTo(ax, ay);
        g.lineTo(cx, cy);
        g.stroke();
      }
    }
    g.lineWidth = 1;
    for (const control of this.tangentControls()) { // thin lines to small squares, as PathPlanner shows them
      const [px, py] = toScreen(this.view, control.wx, control.wy);
      g.strokeStyle = "rgba(255, 255, 255, 0.7)";
      g.beginPath();
      g.moveTo(px, py);
      g.lineTo(control.x, control.y);
      g.stroke();
      g.fillStyle = "#e0e0e0";
      g.strokeStyle = "#000000";
      g.fillRect(control.x - 3, control.y - 3, 6, 6);
      g.strokeRect(control.x - 3, control.y - 3, 6, 6);
    }
    points.forEach((p, i) => {
      const [sx, sy] = toScreen(this.view, p[0], p[1]);
      if (path.builder === "quintic") {
        const [hx, hy] = this.handleScreen(i);
        g.strokeStyle = "#ffd54f";
        g.lineWidth = 2;
        g.beginPath();
        g.moveTo(sx, sy);
        g.lineTo(hx, hy);
        g.stroke();
        g.fillStyle = "#ffd54f";
        g.beginPath();
        g.arc(hx, hy, 4, 0, 2 * Math.PI);
        g.fill();
      }
      g.fillStyle = i === bad ? "#ff2020" : i === this.selectedPoint ? "#ffffff" : isAnchor(path, i) ? "#ff9800" : "#ffd54f";
      g.strokeStyle = "#000000";
      g.lineWidth = 1.5;
      g.beginPath();
      if (isAnchor(path, i)) g.arc(sx, sy, POINT_RADIUS, 0, 2 * Math.PI);
      else g.rect(sx - 4, sy - 4, 8, 8);
      g.fill();
      g.stroke();
    });
  }

  handleScreen(i: number): [number, number] {
    const p = pointsOf(this.path)[i];
    const [sx, sy] = toScreen(this.view, p[0], p[1]);
    const [hx, hy] = handlePosition(sx, sy, screenAngle(this.view, toRadians(p[2], this.angleUnit)), HANDLE_PX);
    return [hx, hy];
  }

  drawSim(g: CanvasRenderingContext2D): void {
    const sim = this.sim;
    if (!sim) return;
    const run = sim.run;
    const n = run.time.findIndex((t) => t > this.simTime);
    const last = n < 0 ? run.time.length - 1 : Math.max(0, n - 1);
    g.strokeStyle = "#00e5ff";
    g.lineWidth = 2;
    g.beginPath();
    for (let i = 0; i <= last; i++) {
      const [sx, sy] = toScreen(this.view, run.true_x[i], run.true_y[i]);
      if (i === 0) g.moveTo(sx, sy);
      else g.lineTo(sx, sy);
    }
    g.stroke();
    const [rx, ry] = toScreen(this.view, run.true_x[last], run.true_y[last]);
    const heading = run.true_heading[last];
    const size = this.robotSize() * this.view.scale;
    g.save();
    g.translate(rx, ry);
    g.rotate(screenAngle(this.view, heading));
    g.fillStyle = "rgba(0,229,255,0.35)";
    g.strokeStyle = "#00e5ff";
    g.fillRect(-size / 2, -size / 2, size, size);
    g.strokeRect(-size / 2, -size / 2, size, size);
    g.beginPath();
    g.moveTo(0, 0);
    g.lineTo(size / 2, 0);
    g.stroke();
    g.restore();
    if (run.lookahead_x) {
      const [lx, ly] = toScreen(this.view, run.lookahead_x[last], run.lookahead_y[last]);
      g.fillStyle = "#ff4081";
      g.beginPath();
      g.arc(lx, ly, 4, 0, 2 * Math.PI);
      g.fill();
    }
  }

  robotSize(): number {
    const robot = this.doc.robot as { drivetrain?: { track_width?: number } } | undefined;
    const width = typeof robot === "object" ? robot?.drivetrain?.track_width : undefined;
    return width ?? (this.lengthUnit === "in" ? 12 : 0.6);
  }

  // --- interaction ----------------------------------------------------------------------------
  eventPoint(event: MouseEvent): [number, number] {
    const rect = this.canvas.getBoundingClientRect();
    return [event.clientX - rect.left, event.clientY - rect.top];
  }

  hit(sx: number, sy: number): { kind: "point" | "handle" | "tangent"; index: number; side?: 1 | -1 } | null {
    const points = pointsOf(this.path);
    if (this.path.builder === "quintic") {
      for (let i = points.length - 1; i >= 0; i--) {
        const [hx, hy] = this.handleScreen(i);
        if (Math.hypot(hx - sx, hy - sy) <= 6) return { kind: "handle", index: i };
      }
    }
    for (let i = points.length - 1; i >= 0; i--) {
      const [px, py] = toScreen(this.view, points[i][0], points[i][1]);
      if (Math.hypot(px - sx, py - sy) <= POINT_RADIUS + 2) return { kind: "point", index: i };
    }
    for (const control of this.tangentControls()) {
      if (Math.abs(control.x - sx) <= 5 && Math.abs(control.y - sy) <= 5) {
        return { kind: "tangent", index: control.index, side: control.side };
      }
    }
    return null;
  }

  /** The selected quintic path's tangent controls on the screen, both sides of every waypoint. */
  tangentControls(): { index: number; side: 1 | -1; x: number; y: number; wx: number; wy: number }[] {
    if (this.path.builder !== "quintic") return [];
    const out: { index: number; side: 1 | -1; x: number; y: number; wx: number; wy: number }[] = [];
    pointsOf(this.path).forEach((p, i) => {
      for (const side of [1, -1] as const) {
        const magnitude = tangentMagnitude(this.path, i, side);
        if (magnitude === null) continue;
        const [cx, cy] = tangentControl(p[0], p[1], toRadians(p[2], this.angleUnit), magnitude, side);
        const [x, y] = toScreen(this.view, cx, cy);
        out.push({ index: i, side, x, y, wx: p[0], wy: p[1] });
      }
    });
    return out;
  }

  snapped(x: number, y: number): [number, number] {
    if (!this.snapping) return [x, y];
    const step = gridStep(this.lengthUnit);
    return [snap(x, step), snap(y, step)];
  }

  bind(): void {
    const canvas = this.canvas;
    canvas.addEventListener("pointerdown", (event) => {
      const [sx, sy] = this.eventPoint(event);
      canvas.setPointerCapture(event.pointerId);
      const mode = $<HTMLSelectElement>("mode").value;
      const marker = this.hitMarker(sx, sy);
      if (marker >= 0 && (mode === "marker" || !this.hit(sx, sy))) { // drag a marker along the path
        this.drag = { kind: "marker", index: marker, lastX: sx, lastY: sy, moved: false,
                      markerS: this.markerPlaces()[marker]! };
        return;
      }
      const zoneEnd = mode === "zone" ? this.hitZoneEnd(sx, sy) : null;
      if (zoneEnd) { // grab an end of an existing zone: the other end stays
        this.drag = { kind: "zone", index: zoneEnd.zone, lastX: sx, lastY: sy, moved: false,
                      zoneStart: zoneEnd.fixed, zoneEnd: zoneEnd.grabbed };
        this.draw();
        return;
      }
      if (mode === "zone" || mode === "marker") {
        const near = this.nearestSample(sx, sy);
        if (near && near.pixels <= 15) {
          this.drag = mode === "zone"
            ? { kind: "zone", index: -1, lastX: sx, lastY: sy, moved: false, zoneStart: near.s, zoneEnd: near.s }
            : { kind: "marker", index: -1, lastX: sx, lastY: sy, moved: false, markerS: near.s };
          this.draw();
          return;
        }
      }
      const hit = this.hit(sx, sy);
      const target = hit ? -1 : this.routine.targetAt(this.view, sx, sy);
      if (target >= 0) { // a routine step's target square: drag it on the field
        this.drag = { kind: "target", index: target, lastX: sx, lastY: sy, moved: false };
        return;
      }
      if (hit) {
        this.selectedPoint = hit.index;
        this.refreshPathPanel();
      }
      this.drag = { kind: hit ? hit.kind : "pan", index: hit ? hit.index : -1, side: hit?.side, lastX: sx, lastY: sy,
                    moved: false };
      this.draw();
    });
    canvas.addEventListener("pointermove", (event) => {
      const drag = this.drag;
      if (!drag) return;
      const [sx, sy] = this.eventPoint(event);
      if (drag.kind === "zone") {
        drag.zoneEnd = this.nearestSample(sx, sy)?.s ?? drag.zoneEnd;
        drag.moved = true;
        this.draw();
        return;
      }
      if (drag.kind === "marker") {
        drag.markerS = this.nearestSample(sx, sy)?.s ?? drag.markerS;
        drag.moved = true;
        this.draw();
        return;
      }
      if (drag.kind === "pan") {
        this.view = pan(this.view, sx - drag.lastX, sy - drag.lastY);
        drag.lastX = sx;
        drag.lastY = sy;
        this.draw();
        return;
      }
      const [wx, wy] = toWorld(this.view, sx, sy);
      if (drag.kind === "target") {
        if (!this.routine.moveTarget(drag.index, ...this.snapped(wx, wy))) return;
        drag.moved = true;
        this.changed();
        return;
      }
      const points = pointsOf(this.path);
      if (drag.kind === "point") {
        const [x, y] = this.snapped(wx, wy);
        if (x === points[drag.index][0] && y === points[drag.index][1]) return;
        if (isAnchor(this.path, drag.index)) movePoint(this.path, drag.index, x, y);
        else moveControl(this.path, drag.index, x, y, !event.altKey); // Alt: a corner, the twin stays
      } else if (drag.kind === "tangent") { // heading and tangent magnitude, as a PathPlanner control point
        const p = points[drag.index];
        const tangent = tangentFromControl(p[0], p[1], wx, wy, drag.side!);
        if (tangent === null) return;
        const heading = this.snapping ? snapHeading(tangent.heading, 15) : tangent.heading;
        setHeading(this.path, drag.index, Math.round(fromRadians(heading, this.angleUnit) * 1e6) / 1e6);
        setTangentMagnitude(this.path, drag.index, drag.side!, tangent.magnitude);
      } else {
        const p = points[drag.index];
        const heading = headingFromHandle(p[0], p[1], wx, wy);
        if (heading === null) return;
        const value = fromRadians(this.snapping ? snapHeading(heading, 15) : heading, this.angleUnit);
        setHeading(this.path, drag.index, Math.round(value * 1e6) / 1e6);
      }
      drag.moved = true;
      this.changed();
    });
    const end = () => {
      const drag = this.drag;
      this.drag = null;
      if (drag?.kind === "zone") {
        const digits = this.lengthUnit === "in" ? 10 : 1000;
        const round = (v: number) => Math.round(v * digits) / digits;
        const [a, b] = [round(drag.zoneStart!), round(drag.zoneEnd!)];
        const zone = zonesOf(this.path)[drag.index];
        if (zone && drag.moved && a !== b) { // an end of an existing zone, dragged along the path
          zone.start = Math.max(0, Math.min(a, b));
          zone.end = Math.max(a, b);
          this.edited();
        } else if (!zone && addZone(this.path, a, b, defaultZoneSpeed(this.doc, this.path)) >= 0) {
          this.edited();
        } else {
          this.draw();
        }
      } else if (drag?.kind === "marker") {
        if (drag.index < 0 || drag.moved) {
          this.placeMarker(drag.index, drag.markerS!);
          this.edited();
        } else {
          this.draw();
        }
      } else if (drag?.moved && drag.kind !== "pan") {
        this.commit();
      }
    };
    canvas.addEventListener("pointerup", end);
    canvas.addEventListener("pointercancel", end);
    canvas.addEventListener("wheel", (event) => {
      event.preventDefault();
      const [sx, sy] = this.eventPoint(event);
      this.view = zoomAt(this.view, Math.exp(-event.deltaY * 0.0015), sx, sy);
      this.draw();
    }, { passive: false });
    canvas.addEventListener("dblclick", (event) => {
      const [sx, sy] = this.eventPoint(event);
      if (this.hit(sx, sy)) return;
      const [wx, wy] = this.snapped(...toWorld(this.view, sx, sy));
      const near = nearestSegment(this.path, wx, wy);
      const threshold = 12 / this.view.scale;
      this.selectedPoint = near.distance <= threshold
        ? insertPoint(this.path, near.after, wx, wy, this.headingAt(near.after))
        : appendPoint(this.path, wx, wy, this.headingAt(pointsOf(this.path).length - 1));
      this.commit();
      this.changed();
    });
    canvas.addEventListener("contextmenu", (event) => {
      event.preventDefault();
      const hit = this.hit(...this.eventPoint(event));
      if (hit?.kind === "point") this.deletePoint(hit.index);
    });
    window.addEventListener("keydown", (event) => this.key(event));
    window.addEventListener("resize", () => this.fit());
    $("undo").addEventListener("click", () => this.step(-1));
    $("redo").addEventListener("click", () => this.step(1));
    $("fit").addEventListener("click", () => this.fit());
    $("save").addEventListener("click", () => void this.save(false));
    $("simulate").addEventListener("click", () => void this.simulate());
    $<HTMLSelectElement>("mode").addEventListener("change", () => this.draw());
    $<HTMLInputElement>("snap").addEventListener("change", (e) => { this.snapping = (e.target as HTMLInputElement).checked; });
    $<HTMLInputElement>("mirror").addEventListener("change", (e) => {
      this.view = { ...this.view, mirror: (e.target as HTMLInputElement).checked };
      this.draw();
    });
    $<HTMLInputElement>("flip").addEventListener("change", (e) => {
      this.view = { ...this.view, flip: (e.target as HTMLInputElement).checked };
      this.draw();
    });
    $<HTMLSelectElement>("field-select").addEventListener("change", (e) => {
      this.field = (e.target as HTMLSelectElement).value;
      this.fit();
    });
    $<HTMLSelectElement>("path-select").addEventListener("change", (e) => {
      this.selectedPath = Number((e.target as HTMLSelectElement).value);
      this.selectedPoint = null;
      this.sim = null;
      this.refreshPathPanel();
      this.showPlan();
      this.draw();
    });
    $<HTMLInputElement>("reversed").addEventListener("change", (e) => {
      if ((e.target as HTMLInputElement).checked) this.path.reversed = true;
      else delete this.path.reversed;
      this.edited();
    });
    $<HTMLInputElement>("tangent-scale").addEventListener("change", (e) => {
      const i = this.selectedPoint;
      if (i === null) return;
      if (setTangentScale(this.path, i, Number((e.target as HTMLInputElement).value))) this.edited();
      else this.status("a tangent scale is a number > 0, on a quintic path without tangent_lengths", true);
    });
    $("add-path").addEventListener("click", () => this.addPath());
    $("delete-path").addEventListener("click", () => {
      if (this.doc.paths.length <= 1) return this.status("a route keeps at least one path", true);
      this.doc.paths.splice(this.selectedPath, 1);
      this.selectedPath = Math.max(0, this.selectedPath - 1);
      this.edited();
    });
    $("export").addEventListener("click", () => void this.exportPlan());
    $<HTMLInputElement>("import-file").addEventListener("change", (e) => void this.importFile(e.target as HTMLInputElement));
    $<HTMLInputElement>("scrubber").addEventListener("input", (e) => {
      cancelAnimationFrame(this.animation);
      this.simTime = Number((e.target as HTMLInputElement).value);
      this.draw();
    });
  }

  /** A change from a control beside the field: record it and plan. */
  edited(): void {
    this.commit();
    this.changed();
  }

  addPath(): void {
    const names = new Set(this.doc.paths.map((p) => p.name));
    let n = this.doc.paths.length + 1;
    while (names.has(`path${n}`)) n++;
    const [x0, y0, x1, y1] = fieldBounds(FIELDS[this.field], this.lengthUnit);
    const cx = (x0 + x1) / 2;
    const cy = (y0 + y1) / 2;
    const d = (x1 - x0) / 6;
    this.doc.paths.push({ name: `path${n}`, builder: "quintic", waypoints: [[cx - d, cy, 0], [cx + d, cy, 0]] });
    this.selectedPath = this.doc.paths.length - 1;
    this.selectedPoint = null;
    this.edited();
  }

  /** The path list, the reversed box, the selected waypoint's tangent scale and the zones. */
  refreshPathPanel(): void {
    this.refreshPathList();
    const path = this.path;
    $<HTMLInputElement>("reversed").checked = path.reversed === true;
    const scale = $<HTMLInputElement>("tangent-scale");
    const i = this.selectedPoint;
    const scalable = path.builder === "quintic" && !Array.isArray(path.tangent_lengths);
    scale.disabled = !scalable || i === null;
    scale.value = i !== null && scalable ? String(tangentScaleOf(path, i)) : "";
    this.refreshZones(path);
    this.refreshMarkers(path);
    this.routine.refresh();
  }

  numberInput(value: number, onChange: (value: number) => void, size = 6): HTMLInputElement {
    const input = document.createElement("input");
    input.type = "number";
    input.step = "any";
    input.value = String(value);
    input.size = size;
    input.addEventListener("change", () => {
      const number = Number(input.value);
      if (input.value.trim() === "" || !Number.isFinite(number)) {
        this.status(`${input.value || "nothing"} is not a number`, true);
        input.value = String(value);
        return;
      }
      onChange(number);
    });
    return input;
  }

  removeButton(onClick: () => void): HTMLButtonElement {
    const remove = document.createElement("button");
    remove.textContent = "remove";
    remove.addEventListener("click", onClick);
    return remove;
  }

  /** The velocity zones: from, to and speed limit typed in, remove. */
  refreshZones(path: PathDoc): void {
    const list = $("zones");
    list.innerHTML = "";
    const unit = this.lengthUnit;
    zonesOf(path).forEach((zone, z) => {
      const item = document.createElement("li");
      item.className = "zone";
      const field = (key: "start" | "end" | "max_velocity") => this.numberInput(zone[key], (value) => {
        zone[key] = value;
        this.edited();
      });
      const start = field("start");
      start.className = "zone-start";
      const end = field("end");
      end.className = "zone-end";
      const speed = field("max_velocity");
      speed.className = "zone-speed";
      item.append(start, " to ", end, ` ${unit}: at most `, speed, ` ${unit}/s `, this.removeButton(() => {
        removeZone(path, z);
        this.edited();
      }));
      list.appendChild(item);
    });
  }

  /** The event markers: name, anchor (kept in place when it changes) and value, remove. */
  refreshMarkers(path: PathDoc): void {
    const list = $("markers");
    list.innerHTML = "";
    const units: Record<MarkerAnchor, string> = { s: this.lengthUnit, before_end_s: this.lengthUnit, t: "s", before_end_t: "s" };
    const labels: Record<MarkerAnchor, string> = { s: "at distance", t: "at time", before_end_s: "distance before the end",
                                                   before_end_t: "time before the end" };
    markersOf(path).forEach((marker, m) => {
      const item = document.createElement("li");
      item.className = "marker";
      const name = document.createElement("input");
      name.className = "marker-name";
      name.value = marker.name;
      name.size = 12;
      name.addEventListener("change", () => {
        if (name.value.trim() === "") {
          this.status("a marker's name must not be empty", true);
          name.value = marker.name;
          return;
        }
        marker.name = name.value.trim();
        this.edited();
      });
      const anchor = anchorOf(marker);
      const select = document.createElement("select");
      select.className = "marker-anchor";
      for (const a of MARKER_ANCHORS) {
        const option = document.createElement("option");
        option.value = a;
        option.textContent = labels[a];
        select.appendChild(option);
      }
      select.value = anchor;
      select.addEventListener("change", () => {
        const next = select.value as MarkerAnchor;
        const place = this.selectedPlan()?.markers?.[m];
        const entry = this.selectedPlan();
        const value = place && entry?.length !== undefined && entry.duration !== undefined
          ? anchorValue(next, place, entry.length, entry.duration) : (marker[anchor] ?? 0);
        const digits = next.endsWith("t") || this.lengthUnit === "m" ? 1000 : 10;
        setMarkerAnchor(path, m, next, Math.round(value * digits) / digits);
        this.edited();
      });
      const value = this.numberInput(marker[anchor] ?? 0, (v) => {
        setMarkerAnchor(path, m, anchor, v);
        this.edited();
      });
      value.className = "marker-value";
      const place = document.createElement("span");
      place.className = "marker-place";
      item.append(name, " ", select, " ", value, ` ${units[anchor]} `, place, " ", this.removeButton(() => {
        removeMarker(path, m);
        this.edited();
      }));
      list.appendChild(item);
    });
    this.showMarkerPlaces();
  }

  /** Beside each marker, where the core resolved it on the plan (distance and time). */
  showMarkerPlaces(): void {
    const resolved = this.selectedPlan()?.markers ?? [];
    const digits = this.lengthUnit === "in" ? 1 : 3;
    document.querySelectorAll<HTMLSpanElement>("#markers li .marker-place").forEach((span, m) => {
      const place = resolved[m];
      span.textContent = place ? `(${place.s.toFixed(digits)} ${this.lengthUnit}, ${place.t.toFixed(2)} s)` : "";
    });
  }

  async exportPlan(): Promise<void> {
    const format = $<HTMLSelectElement>("export-format").value;
    try {
      const result = await api.export(this.doc, this.path.name, format, this.file);
      const link = document.createElement("a");
      link.href = URL.createObjectURL(new Blob([result.text], { type: "text/plain" }));
      link.download = result.file;
      document.body.appendChild(link);
      link.click();
      link.remove();
      this.status(`exported ${result.file}`);
    } catch (error) {
      this.status(error instanceof ApiError ? error.body.error : String(error), true);
    }
  }

  /** Where a new routine step starts from: the selected waypoint (else the path's last), the path. */
  stepContext(): StepContext {
    const points = pointsOf(this.path);
    const p = points[this.selectedPoint ?? points.length - 1] ?? [0, 0];
    const commands = Array.isArray(this.doc.commands) ? (this.doc.commands as string[]) : [];
    return { x: p[0], y: p[1], heading: p.length > 2 ? p[2] : 0, path: this.path.name, command: commands[0] };
  }

  headingAt(i: number): number {
    const p = pointsOf(this.path)[Math.max(0, i)];
    return p && p.length > 2 ? p[2] : 0;
  }

  key(event: KeyboardEvent): void {
    if ((event.target as HTMLElement).tagName === "INPUT") return;
    const mod = event.ctrlKey || event.metaKey;
    if (mod && event.key.toLowerCase() === "z") {
      event.preventDefault();
      this.step(event.shiftKey ? 1 : -1);
    } else if (mod && event.key.toLowerCase() === "y") {
      event.preventDefault();
      this.step(1);
    } else if (mod && event.key.toLowerCase() === "s") {
      event.preventDefault();
      void this.save(false);
    } else if ((event.key === "Delete" || event.key === "Backspace") && this.selectedPoint !== null) {
      this.deletePoint(this.selectedPoint);
    } else if (event.key === "g") {
      this.snapping = !this.snapping;
      $<HTMLInputElement>("snap").checked = this.snapping;
    }
  }

  deletePoint(i: number): void {
    if (deletePoint(this.path, i)) {
      this.selectedPoint = null;
      this.commit();
      this.changed();
    } else {
      this.status("a path keeps at least two waypoints", true);
    }
  }

  commit(): void {
    this.undo.push(JSON.stringify(this.doc));
    this.updateUndoButtons();
  }

  step(direction: number): void {
    const text = direction < 0 ? this.undo.undo() : this.undo.redo();
    if (text === null) return;
    this.doc = JSON.parse(text);
    this.selectedPath = Math.min(this.selectedPath, this.doc.paths.length - 1);
    this.selectedPoint = null;
    this.updateUndoButtons();
    this.changed();
  }

  updateUndoButtons(): void {
    $<HTMLButtonElement>("undo").disabled = !this.undo.canUndo();
    $<HTMLButtonElement>("redo").disabled = !this.undo.canRedo();
  }

  status(text: string, error = false): void {
    const element = $("status");
    element.textContent = text;
    element.className = error ? "error" : "ok";
  }

  async save(force: boolean): Promise<void> {
    const file = $<HTMLInputElement>("file-name").value.trim();
    const sameFile = file === this.file;
    try {
      const result = await api.save(this.doc, file, sameFile ? this.version : null, force);
      this.file = result.file;
      this.version = result.version;
      this.status(`saved ${result.file}`);
    } catch (error) {
      if (error instanceof ApiError && error.body.conflict && !force) {
        if (window.confirm(`${error.body.error}. Overwrite it?`)) return this.save(true);
        this.status(`not saved: ${error.body.error}`, true);
      } else {
        this.status(error instanceof ApiError ? error.body.error : String(error), true);
      }
    }
  }

  /** One line of figures of a simulated run (the whole route or one path). */
  simFigures(s: Record<string, number | boolean | string>): string {
    const n = (key: string) => Number(s[key]);
    const unit = this.lengthUnit;
    const digits = unit === "in" ? 2 : 4;
    return `RMS cross-track ${n("rms_cross_track_error").toFixed(digits)} ${unit}, ` +
      `max ${n("max_cross_track_error").toFixed(digits)} ${unit}, final ${n("final_position_error").toFixed(digits)} ${unit} / ` +
      `${((n("final_heading_error") * 180) / Math.PI).toFixed(2)} deg, finish ${n("finish_time").toFixed(2)} s ` +
      `(${n("finish_excess") >= 0 ? "+" : ""}${n("finish_excess").toFixed(2)} s against the plan)`;
  }

  /** One line of a routine's run: when it was done, its steps and events, where it ended. */
  routineFigures(s: Record<string, number | boolean | string>): string {
    const unit = this.lengthUnit;
    const digits = unit === "in" ? 1 : 3;
    const how = s.done ? `done at ${Number(s.finish_time).toFixed(2)} s` : `not done after ${s.timeout} s`;
    return `routine ${how}${s.cancelled ? ", cancelled" : ""}${s.fault ? `, fault: ${s.fault}` : ""}; ` +
      `${s.steps} steps, ${s.events} events; ends at (${Number(s.final_x).toFixed(digits)}, ` +
      `${Number(s.final_y).toFixed(digits)}) ${unit}`;
  }

  async simulate(): Promise<void> {
    this.status("simulating...");
    const whole = $<HTMLSelectElement>("sim-scope").value === "route";
    try {
      this.sim = await api.simulate(this.doc, whole ? null : this.path.name);
    } catch (error) {
      this.status(error instanceof ApiError ? error.body.error : String(error), true);
      return;
    }
    const what = this.sim.path === null ? `the whole route (${this.sim.paths.join(", ")})` : `path ${this.sim.path}`;
    $("summary").textContent = this.sim.routine ? this.routineFigures(this.sim.summary)
      : `${this.simFigures(this.sim.summary)}: ${what}`;
    const legs = $("legs");
    legs.innerHTML = "";
    for (const line of this.sim.lines ?? []) {
      const item = document.createElement("li");
      item.textContent = line.trim();
      legs.appendChild(item);
    }
    if (this.sim.path === null && !this.sim.routine) {
      for (const leg of this.sim.legs) {
        const item = document.createElement("li");
        item.textContent = `${leg.path}: ${this.simFigures(leg)}`;
        legs.appendChild(item);
      }
    }
    const scrubber = $<HTMLInputElement>("scrubber");
    const end = this.sim.run.time[this.sim.run.time.length - 1];
    scrubber.max = String(end);
    scrubber.disabled = false;
    this.status("simulated");
    const started = performance.now();
    const frame = () => {
      const speed = Number($<HTMLSelectElement>("sim-speed").value) || 1;
      this.simTime = Math.min(end, ((performance.now() - started) / 1000) * speed);
      scrubber.value = String(this.simTime);
      this.draw();
      if (this.simTime < end && this.sim) this.animation = requestAnimationFrame(frame);
      else document.body.dataset.simulated = "done";
    };
    document.body.dataset.simulated = "running";
    this.animation = requestAnimationFrame(frame);
  }

  async importFile(input: HTMLInputElement): Promise<void> {
    const file = input.files?.[0];
    if (!file) return;
    const bytes = new Uint8Array(await file.arrayBuffer());
    let binary = "";
    for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    try {
      const result = await api.import(file.name, btoa(binary));
      const list = $("warnings");
      list.innerHTML = "";
      for (const warning of result.warnings) {
        const item = document.createElement("li");
        item.textContent = warning;
        list.appendChild(item);
      }
      $("import-format").textContent = `imported ${file.name} (${result.format}), ${result.warnings.length} warning(s)`;
      const stem = file.name.replace(/\.[^.]*$/, "").replace(/[^A-Za-z0-9_.-]+/g, "_") || "imported";
      $<HTMLInputElement>("file-name").value = `${stem}.json`;
      this.load(result.document, true);
    } catch (error) {
      this.status(error instanceof ApiError ? error.body.error : String(error), true);
    }
    input.value = "";
  }
}

const editor = new Editor();
editor.start().catch((error) => {
  document.body.dataset.failed = String(error);
  console.error(error);
});
