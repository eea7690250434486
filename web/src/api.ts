// The server's JSON API (python/tread/editor/server.py). The page only calls it.
import type { RouteDoc } from "./model.js";

export interface ApiErrorBody {
  error: string;
  field: string | null;
  waypoint?: number | null;
  path?: number | null;
  /** The routine step (top level) the error names. */
  step?: number | null;
  conflict?: boolean;
}

export class ApiError extends Error {
  constructor(readonly status: number, readonly body: ApiErrorBody) {
    super(body.error);
  }
}

export interface PlannedPath {
  name: string;
  index: number;
  error: string | null;
  waypoint: number | null;
  length?: number;
  duration?: number;
  geometry?: { x: number[]; y: number[]; s: number[]; curvature: number[] };
  samples?: { t: number[]; s: number[]; velocity: number[]; acceleration: number[]; curvature: number[];
              x: number[]; y: number[]; binding: string[] };
  /** The path's markers where the core resolved them: arc length (route unit) and time (s). */
  markers?: { name: string; s: number; t: number }[];
}

export interface PlanResult {
  units: { length: "m" | "in"; angle: "rad" | "deg" };
  paths: PlannedPath[];
  feasible: boolean;
}

export interface SimResult {
  /** The path simulated alone, or null for the whole route (every path in order). */
  path: string | null;
  paths: string[];
  summary: Record<string, number | boolean | string>;
  legs: ({ path: string } & Record<string, number>)[];
  /** The route's routine was run (its RoutineRunner on the simulator): lines, one per step and event. */
  routine: boolean;
  lines?: string[];
  run: Record<string, number[]>;
}

export interface RouteInfo {
  document: RouteDoc;
  file: string;
  folder: string;
  version: string | null;
  new: boolean;
}

async function call<T>(url: string, body?: unknown): Promise<T> {
  const response = await fetch(url, body === undefined ? {} : {
    method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body),
  });
  const data = await response.json();
  if (!response.ok) throw new ApiError(response.status, data as ApiErrorBody);
  return data as T;
}

export const api = {
  route: () => call<RouteInfo>("/api/route"),
  plan: (document: RouteDoc) => call<PlanResult>("/api/plan", { document }),
  simulate: (document: RouteDoc, path: string | null) =>
    call<SimResult>("/api/simulate", path === null ? { document } : { document, path }),
  save: (document: RouteDoc, file: string, version: string | null, force: boolean) =>
    call<{ file: string; version: string }>("/api/save", { document, file, version, force }),
  export: (document: RouteDoc, path: string, format: string, file: string) =>
    call<{ file: string; text: string }>("/api/export", { document, path, format, file }),
  import: (name: string, content: string) =>
    call<{ document: RouteDoc; format: string; warnings: string[] }>("/api/import", { name, content }),
};
