// The route's routine as the page edits it: a list of steps of the routine contract (moves, turns,
// swings, follows, waits, commands), each one JSON object {"step": name, ...fields} in the
// route's declared units. The server validates and runs them; here are only the list edits and
// the field table the step editor is drawn from. Unit-tested in test/routine.test.ts.

export type StepKind =
  | "move_to_point" | "move_to_pose" | "turn_to_heading" | "turn_to_point" | "swing_to_heading"
  | "drive_distance" | "follow" | "wait_until" | "wait_until_done" | "wait" | "command" | "parallel"
  | "cancel_all";

export interface Step {
  step: StepKind;
  [field: string]: unknown;
}

/** How a field is typed in: a length or angle (the route's units), a plain number, seconds, a
 * yes/no box, one of some choices, a path of the route, free text, or steps as JSON (parallel). */
export type FieldKind = "length" | "angle" | "number" | "time" | "speed" | "bool" | "choice" | "path" | "text" | "steps";

export interface FieldSpec {
  name: string;
  kind: FieldKind;
  required?: boolean;
  choices?: string[];
}

const DIRECTIONS = ["shortest", "clockwise", "counter_clockwise"];
// The exit options every motion takes: a drive's in the length unit (per s), a turn's in the angle unit.
const EXITS: FieldSpec[] = [
  { name: "max_speed", kind: "speed" }, { name: "min_speed", kind: "speed" },
  { name: "early_exit_range", kind: "number" }, { name: "timeout", kind: "time" },
  { name: "settle_error", kind: "number" }, { name: "settle_time", kind: "time" },
  { name: "stop_speed", kind: "speed" }, { name: "stop_time", kind: "time" },
];

/** The exit options' names: the step editor folds them away under "options". */
export const EXIT_OPTION_NAMES = new Set(EXITS.map((f) => f.name));

/** The fields of each step, required first, as the routine contract names them. */
export const STEP_FIELDS: Record<StepKind, FieldSpec[]> = {
  move_to_point: [{ name: "x", kind: "length", required: true }, { name: "y", kind: "length", required: true },
                  { name: "forwards", kind: "bool" }, ...EXITS],
  move_to_pose: [{ name: "x", kind: "length", required: true }, { name: "y", kind: "length", required: true },
                 { name: "heading", kind: "angle", required: true }, { name: "forwards", kind: "bool" },
                 { name: "lead", kind: "number" }, ...EXITS],
  turn_to_heading: [{ name: "heading", kind: "angle", required: true },
                    { name: "direction", kind: "choice", choices: DIRECTIONS }, ...EXITS],
  turn_to_point: [{ name: "x", kind: "length", required: true }, { name: "y", kind: "length", required: true },
                  { name: "forwards", kind: "bool" }, { name: "direction", kind: "choice", choices: DIRECTIONS },
                  ...EXITS],
  swing_to_heading: [{ name: "heading", kind: "angle", required: true },
                     { name: "side", kind: "choice", choices: ["left", "right"], required: true },
                     { name: "direction", kind: "choice", choices: DIRECTIONS }, ...EXITS],
  drive_distance: [{ name: "distance", kind: "length", required: true }, { name: "heading", kind: "angle" }, ...EXITS],
  follow: [{ name: "path", kind: "path", required: true }, { name: "timeout", kind: "time" },
           { name: "early_exit_range", kind: "length" }],
  wait_until: [],
  wait_until_done: [],
  wait: [{ name: "time", kind: "time", required: true }],
  command: [{ name: "name", kind: "text", required: true }],
  parallel: [{ name: "branches", kind: "steps", required: true },
             { name: "until", kind: "choice", choices: ["all", "any", "first"], required: true }],
  cancel_all: [],
};

export const STEP_KINDS = Object.keys(STEP_FIELDS) as StepKind[];

/** What a wait_until waits for: exactly one of these fields (m or rad, s, a fraction, a name). */
export const WAIT_UNTIL_KEYS = ["distance", "time", "fraction", "event"] as const;
export type WaitUntilKey = (typeof WAIT_UNTIL_KEYS)[number];

/** Where a new step starts from: a place on the field and a path (the page's selection). */
export interface StepContext {
  x: number;
  y: number;
  heading: number;
  path: string;
  command?: string;
}

/** A new step of kind with its required fields filled in from the context. */
export function newStep(kind: StepKind, context: StepContext): Step {
  const round = (v: number) => Math.round(v * 1000) / 1000;
  switch (kind) {
    case "move_to_point": case "turn_to_point": return { step: kind, x: round(context.x), y: round(context.y) };
    case "move_to_pose": return { step: kind, x: round(context.x), y: round(context.y), heading: round(context.heading) };
    case "turn_to_heading": return { step: kind, heading: round(context.heading) };
    case "swing_to_heading": return { step: kind, heading: round(context.heading), side: "left" };
    case "drive_distance": return { step: kind, distance: 12 };
    case "follow": return { step: kind, path: context.path };
    case "wait_until": return { step: kind, fraction: 0.5 };
    case "wait": return { step: kind, time: 0.5 };
    case "command": return { step: kind, name: context.command ?? "intake" };
    case "parallel": return { step: kind, branches: [[{ step: "wait", time: 0.5 }], [{ step: "command", name: "intake" }]],
                              until: "all" };
    default: return { step: kind };
  }
}

/** The routine's steps (document.routine), [] without one. */
export function stepsOf(doc: { routine?: unknown }): Step[] {
  return Array.isArray(doc.routine) ? (doc.routine as Step[]) : [];
}

/** Put steps back into the document: no routine entry when there are none. */
export function setSteps(doc: { routine?: unknown }, steps: Step[]): void {
  if (steps.length === 0) delete doc.routine;
  else doc.routine = steps;
}

/** Move step `from` so that it ends up at index `to` (0 .. length - 1). False when nothing moves. */
export function moveStep(steps: Step[], from: number, to: number): boolean {
  if (from < 0 || from >= steps.length || to < 0 || to >= steps.length || from === to) return false;
  const [step] = steps.splice(from, 1);
  steps.splice(to, 0, step);
  return true;
}

/** The index a step dragged from `from` lands at when dropped on row `row`, in its upper half
 * (before it) or its lower half (after it). */
export function dropIndex(from: number, row: number, lowerHalf: boolean): number {
  const target = lowerHalf ? row + 1 : row;
  return target > from ? target - 1 : target;
}

/** Set field spec of step from what was typed (a string, or a box's true/false). An empty optional
 * field is removed. Returns an error message for a value that cannot be the field's, else null. */
export function setField(step: Step, spec: FieldSpec, input: string | boolean): string | null {
  if (spec.kind === "bool") {
    if (input === true || input === "true") step[spec.name] = true;
    else if (input === false || input === "false") step[spec.name] = false;
    else delete step[spec.name];
    return null;
  }
  const text = String(input).trim();
  if (text === "") {
    if (spec.required) return `${spec.name} is required`;
    delete step[spec.name];
    return null;
  }
  switch (spec.kind) {
    case "choice":
      if (!spec.choices!.includes(text)) return `${spec.name} must be one of ${spec.choices!.join(", ")}`;
      step[spec.name] = text;
      return null;
    case "path": case "text":
      step[spec.name] = text;
      return null;
    case "steps": {
      let value: unknown;
      try {
        value = JSON.parse(text);
      } catch {
        return `${spec.name} must be JSON: a list of branches, each a list of steps`;
      }
      if (!Array.isArray(value) || !value.every((b) => Array.isArray(b))) {
        return `${spec.name} must be a list of branches, each a list of steps`;
      }
      step[spec.name] = value;
      return null;
    }
    default: {
      const value = Number(text);
      if (!Number.isFinite(value)) return `${spec.name} must be a number, got ${text}`;
      step[spec.name] = value;
      return null;
    }
  }
}

/** The one field a wait_until gives ("fraction" when it gives none). */
export function waitUntilKey(step: Step): WaitUntilKey {
  return WAIT_UNTIL_KEYS.find((k) => k in step) ?? "fraction";
}

/** Make a wait_until wait for key = value (a number; a name for "event"). Null, or an error. */
export function setWaitUntil(step: Step, key: WaitUntilKey, input: string): string | null {
  const text = input.trim();
  let value: string | number = text;
  if (key !== "event") {
    value = Number(text);
    if (text === "" || !Number.isFinite(value)) return `${key} must be a number, got ${text || "nothing"}`;
  } else if (text === "") {
    return "event must name a marker or event";
  }
  for (const k of WAIT_UNTIL_KEYS) delete step[k];
  step[key] = value;
  return null;
}

/** The step's place on the field (route units), for the steps that drive to or face one. */
export function stepTarget(step: Step): [number, number] | null {
  return typeof step.x === "number" && typeof step.y === "number" ? [step.x, step.y] : null;
}
