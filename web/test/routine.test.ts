import { test } from "node:test";
import assert from "node:assert/strict";
import {
  STEP_FIELDS, STEP_KINDS, Step, dropIndex, moveStep, newStep, setField, setSteps, setWaitUntil, stepsOf, waitUntilKey,
} from "../src/routine.js";

const context = { x: 12.34567, y: -24, heading: 90, path: "sweep" };

test("the step vocabulary is the routine contract's", () => {
  assert.deepEqual(STEP_KINDS, ["move_to_point", "move_to_pose", "turn_to_heading", "turn_to_point", "swing_to_heading",
                                "drive_distance", "follow", "wait_until", "wait_until_done", "wait", "command", "parallel",
                                "cancel_all"]);
  assert.deepEqual(STEP_FIELDS.move_to_pose.filter((f) => f.required).map((f) => f.name), ["x", "y", "heading"]);
  assert.deepEqual(STEP_FIELDS.swing_to_heading.find((f) => f.name === "side")!.choices, ["left", "right"]);
});

test("a new step carries its required fields from the selection", () => {
  assert.deepEqual(newStep("move_to_point", context), { step: "move_to_point", x: 12.346, y: -24 });
  assert.deepEqual(newStep("follow", context), { step: "follow", path: "sweep" });
  assert.deepEqual(newStep("turn_to_heading", context), { step: "turn_to_heading", heading: 90 });
  assert.deepEqual(newStep("wait_until_done", context), { step: "wait_until_done" });
  for (const kind of STEP_KINDS) {
    const step = newStep(kind, context);
    for (const field of STEP_FIELDS[kind].filter((f) => f.required)) assert.ok(field.name in step, `${kind}.${field.name}`);
  }
});

test("reordering moves one step and keeps the others in order", () => {
  const steps: Step[] = ["a", "b", "c", "d"].map((name) => ({ step: "command", name }));
  assert.equal(moveStep(steps, 0, 2), true);
  assert.deepEqual(steps.map((s) => s.name), ["b", "c", "a", "d"]);
  assert.equal(moveStep(steps, 3, 0), true);
  assert.deepEqual(steps.map((s) => s.name), ["d", "b", "c", "a"]);
  assert.equal(moveStep(steps, 1, 1), false);
  assert.equal(moveStep(steps, 0, 4), false);
  // dropped on the lower half of row 2 (after it), from row 0: it lands at index 2
  assert.equal(dropIndex(0, 2, true), 2);
  assert.equal(dropIndex(0, 2, false), 1);
  assert.equal(dropIndex(3, 0, false), 0);
  assert.equal(dropIndex(3, 1, true), 2);
});

test("fields typed in: numbers, choices, optional ones removed when emptied, bad values refused", () => {
  const step = newStep("turn_to_heading", context);
  const spec = (name: string) => STEP_FIELDS.turn_to_heading.find((f) => f.name === name)!;
  assert.equal(setField(step, spec("heading"), "45"), null);
  assert.equal(step.heading, 45);
  assert.match(setField(step, spec("heading"), "")!, /required/);
  assert.match(setField(step, spec("heading"), "north")!, /must be a number/);
  assert.equal(step.heading, 45);
  assert.equal(setField(step, spec("direction"), "clockwise"), null);
  assert.match(setField(step, spec("direction"), "left")!, /one of shortest, clockwise, counter_clockwise/);
  assert.equal(setField(step, spec("timeout"), "2"), null);
  assert.equal(setField(step, spec("timeout"), ""), null);
  assert.deepEqual(step, { step: "turn_to_heading", heading: 45, direction: "clockwise" });
  const parallel = newStep("parallel", context);
  const branches = STEP_FIELDS.parallel[0];
  assert.match(setField(parallel, branches, "[1]")!, /list of branches/);
  assert.equal(setField(parallel, branches, '[[{"step": "wait", "time": 1}]]'), null);
  assert.deepEqual(parallel.branches, [[{ step: "wait", time: 1 }]]);
});

test("a wait_until waits for exactly one thing", () => {
  const step = newStep("wait_until", context);
  assert.equal(waitUntilKey(step), "fraction");
  assert.equal(setWaitUntil(step, "event", "intake_on"), null);
  assert.deepEqual(step, { step: "wait_until", event: "intake_on" });
  assert.match(setWaitUntil(step, "distance", "far")!, /must be a number/);
  assert.equal(setWaitUntil(step, "distance", "10"), null);
  assert.deepEqual(step, { step: "wait_until", distance: 10 });
});

test("the routine lives in document.routine, absent when empty", () => {
  const doc: { routine?: unknown } = {};
  assert.deepEqual(stepsOf(doc), []);
  setSteps(doc, [{ step: "cancel_all" }]);
  assert.deepEqual(doc.routine, [{ step: "cancel_all" }]);
  setSteps(doc, []);
  assert.equal("routine" in doc, false);
});
