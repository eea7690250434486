// The routine's step list beside the field: add, edit, delete and reorder (drag a row by its grip)
// the steps of document.routine. Every change goes through the host's edited(), so it is one undo
// step and is planned and validated by the server like any other edit.
import { View, toScreen } from "./geometry.js";
import {
  EXIT_OPTION_NAMES, FieldSpec, STEP_FIELDS, STEP_KINDS, Step, StepContext, StepKind, WAIT_UNTIL_KEYS, WaitUntilKey, dropIndex, moveStep,
  newStep, setField, setSteps, setWaitUntil, stepTarget, stepsOf, waitUntilKey,
} from "./routine.js";

export interface RoutineHost {
  readonly doc: { routine?: unknown; paths: { name: string }[] };
  readonly lengthUnit: string;
  readonly angleUnit: string;
  /** Where a new step starts from (the selected waypoint, the selected path). */
  stepContext(): StepContext;
  /** The document changed: record an undo step and plan. */
  edited(): void;
  status(text: string, error?: boolean): void;
}

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

export class RoutinePanel {
  private dragFrom: number | null = null;

  constructor(private readonly host: RoutineHost) {
    const kinds = $<HTMLSelectElement>("step-kind");
    for (const kind of STEP_KINDS) {
      const option = document.createElement("option");
      option.value = kind;
      option.textContent = kind;
      kinds.appendChild(option);
    }
    $("add-step").addEventListener("click", () => this.add(kinds.value as StepKind));
  }

  get steps(): Step[] {
    return stepsOf(this.host.doc);
  }

  add(kind: StepKind): void {
    const steps = this.steps;
    steps.push(newStep(kind, this.host.stepContext()));
    setSteps(this.host.doc, steps);
    this.host.edited();
  }

  /** Rebuild the list from the document. */
  refresh(): void {
    const list = $("routine");
    list.innerHTML = "";
    this.steps.forEach((step, index) => list.appendChild(this.row(step, index)));
    $("routine-empty").hidden = this.steps.length > 0;
  }

  /** Mark the row of the step the server's error names (null: none). */
  markError(index: number | null): void {
    document.querySelectorAll<HTMLLIElement>("#routine > li.step").forEach((row, i) => {
      row.classList.toggle("step-error", i === index);
    });
  }

  private row(step: Step, index: number): HTMLLIElement {
    const item = document.createElement("li");
    item.className = "step";
    item.dataset.index = String(index);
    const grip = document.createElement("span");
    grip.className = "step-grip";
    grip.textContent = "\u2630";
    grip.title = "drag to reorder";
    grip.draggable = true;
    grip.addEventListener("dragstart", (event) => {
      this.dragFrom = index;
      event.dataTransfer?.setData("text/plain", String(index));
      if (event.dataTransfer) event.dataTransfer.effectAllowed = "move";
    });
    grip.addEventListener("dragend", () => { this.dragFrom = null; });
    item.addEventListener("dragover", (event) => {
      if (this.dragFrom === null) return;
      event.preventDefault();
      const lower = this.lowerHalf(item, event);
      item.classList.toggle("drop-before", !lower);
      item.classList.toggle("drop-after", lower);
    });
    item.addEventListener("dragleave", () => item.classList.remove("drop-before", "drop-after"));
    item.addEventListener("drop", (event) => {
      event.preventDefault();
      const from = this.dragFrom ?? Number(event.dataTransfer?.getData("text/plain"));
      this.dragFrom = null;
      if (!Number.isInteger(from)) return;
      if (moveStep(this.steps, from, dropIndex(from, index, this.lowerHalf(item, event)))) this.host.edited();
      else this.refresh();
    });
    const label = document.createElement("b");
    label.className = "step-kind";
    label.textContent = `${index + 1}. ${step.step}`;
    item.append(grip, " ", label, " ");
    if (step.step === "wait_until") item.append(this.waitUntilEditor(step));
    const specs = STEP_FIELDS[step.step] ?? [];
    for (const spec of specs.filter((f) => !EXIT_OPTION_NAMES.has(f.name))) item.append(this.fieldEditor(step, spec));
    const exits = specs.filter((f) => EXIT_OPTION_NAMES.has(f.name));
    if (exits.length > 0) { // the exit options, folded unless one is set
      const details = document.createElement("details");
      details.className = "step-options";
      details.open = exits.some((f) => f.name in step);
      const summary = document.createElement("summary");
      summary.textContent = "options";
      details.append(summary, ...exits.map((spec) => this.fieldEditor(step, spec)));
      item.append(details);
    }
    const remove = document.createElement("button");
    remove.className = "step-remove";
    remove.textContent = "remove";
    remove.addEventListener("click", () => {
      const steps = this.steps;
      steps.splice(index, 1);
      setSteps(this.host.doc, steps);
      this.host.edited();
    });
    item.append(" ", remove);
    return item;
  }

  private lowerHalf(item: HTMLElement, event: DragEvent): boolean {
    const rect = item.getBoundingClientRect();
    return event.clientY > rect.top + rect.height / 2;
  }

  private unitOf(spec: FieldSpec): string {
    switch (spec.kind) {
      case "length": return ` ${this.host.lengthUnit}`;
      case "angle": return ` ${this.host.angleUnit}`;
      case "time": return " s";
      default: return "";
    }
  }

  /** Apply what was typed; a refused value puts the field back and says why. */
  private apply(step: Step, spec: FieldSpec, value: string | boolean): void {
    const error = setField(step, spec, value);
    if (error) {
      this.host.status(`step ${step.step}: ${error}`, true);
      this.refresh();
      return;
    }
    this.host.edited();
  }

  private select(options: string[], value: string): HTMLSelectElement {
    const select = document.createElement("select");
    for (const text of options) {
      const option = document.createElement("option");
      option.value = text;
      option.textContent = text === "" ? "(default)" : text;
      select.appendChild(option);
    }
    select.value = value;
    return select;
  }

  private fieldEditor(step: Step, spec: FieldSpec): HTMLLabelElement {
    const label = document.createElement("label");
    label.className = `step-field field-${spec.name}`;
    label.append(`${spec.name} `);
    const current = step[spec.name];
    let input: HTMLInputElement | HTMLSelectElement | HTMLTextAreaElement;
    if (spec.kind === "bool") {
      input = this.select(["", "true", "false"], current === undefined ? "" : String(current));
      input.addEventListener("change", () => this.apply(step, spec, (input as HTMLSelectElement).value));
    } else if (spec.kind === "choice" || spec.kind === "path") {
      const options = spec.kind === "path" ? this.host.doc.paths.map((p) => p.name) : spec.choices!;
      input = this.select(spec.required ? options : ["", ...options], current === undefined ? "" : String(current));
      input.addEventListener("change", () => this.apply(step, spec, input.value));
    } else if (spec.kind === "steps") {
      input = document.createElement("textarea");
      input.rows = 2;
      input.cols = 40;
      input.value = JSON.stringify(current ?? []);
      input.addEventListener("change", () => this.apply(step, spec, input.value));
    } else {
      input = document.createElement("input");
      input.size = spec.kind === "text" ? 12 : 6;
      input.value = current === undefined ? "" : String(current);
      input.placeholder = spec.required ? "" : "default";
      input.addEventListener("change", () => this.apply(step, spec, input.value));
    }
    label.append(input, this.unitOf(spec));
    return label;
  }

  private waitUntilEditor(step: Step): HTMLSpanElement {
    const span = document.createElement("span");
    span.className = "step-field field-until";
    const key = waitUntilKey(step);
    const which = this.select([...WAIT_UNTIL_KEYS], key);
    const value = document.createElement("input");
    value.size = 8;
    value.value = step[key] === undefined ? "" : String(step[key]);
    const change = () => {
      const error = setWaitUntil(step, which.value as WaitUntilKey, value.value);
      if (error) {
        this.host.status(`step wait_until: ${error}`, true);
        if (which.value !== key) return; // a new kind: wait for its value
        this.refresh();
        return;
      }
      this.host.edited();
    };
    which.addEventListener("change", change);
    value.addEventListener("change", change);
    span.append(which, " ", value);
    return span;
  }

  /** The top-level step whose target square is under screen point (sx, sy), or -1. */
  targetAt(view: View, sx: number, sy: number): number {
    const steps = this.steps;
    for (let i = steps.length - 1; i >= 0; i--) {
      const target = stepTarget(steps[i]);
      if (!target) continue;
      const [x, y] = toScreen(view, target[0], target[1]);
      if (Math.abs(x - sx) <= 8 && Math.abs(y - sy) <= 8) return i;
    }
    return -1;
  }

  /** Move step i's target to (x, y) (route units, to 0.001). False when nothing changes. */
  moveTarget(i: number, x: number, y: number): boolean {
    const step = this.steps[i];
    const round = (v: number) => Math.round(v * 1000) / 1000;
    if (!step || !stepTarget(step) || (step.x === round(x) && step.y === round(y))) return false;
    step.x = round(x);
    step.y = round(y);
    return true;
  }

  /** The steps' targets on the field: numbered squares where a move goes or a turn faces. */
  drawTargets(g: CanvasRenderingContext2D, view: View): void {
    g.font = "bold 11px system-ui, sans-serif";
    this.steps.forEach((step, index) => {
      const target = stepTarget(step);
      if (!target) return;
      const [x, y] = toScreen(view, target[0], target[1]);
      g.fillStyle = step.step === "turn_to_point" ? "rgba(255,255,255,0.2)" : "rgba(118,255,3,0.85)";
      g.strokeStyle = "#000000";
      g.lineWidth = 1.5;
      g.fillRect(x - 8, y - 8, 16, 16);
      g.strokeRect(x - 8, y - 8, 16, 16);
      g.fillStyle = "#000000";
      g.fillText(String(index + 1), x - 3.5 * String(index + 1).length, y + 4);
    });
  }
}
