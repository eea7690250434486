// The Bezier handles as PathPlanner and path.jerryio show them: each anchor's controls on handles
// from the anchor, a dragged control turning the one opposite (smooth joint), an anchor carrying both.
import { test } from "node:test";
import assert from "node:assert/strict";
import { bezierHandles, interpolate, mirroredControl, twinControl } from "../src/geometry.js";
import { PathDoc, moveControl, movePoint, pointsOf } from "../src/model.js";

const close = (a: number[], b: number[], tol = 1e-12) =>
  assert.ok(a.every((v, i) => Math.abs(v - b[i]) <= tol), `${JSON.stringify(a)} != ${JSON.stringify(b)}`);

// two segments: anchors 0, 3, 6; the joint at 3 is smooth (2, 3, 4 on one line).
const chain = (): PathDoc => ({ name: "b", builder: "bezier",
                                control_points: [[0, 0], [3, 0], [6, 3], [9, 3], [12, 3], [15, 0], [18, 0]] });

test("each control hangs on a handle from its own anchor", () => {
  assert.deepEqual(bezierHandles(7), [[1, 0], [2, 3], [4, 3], [5, 6]]);
  assert.deepEqual(bezierHandles(4), [[1, 0], [2, 3]]);
});

test("the twin of a control is across its anchor; end controls have none", () => {
  assert.deepEqual(twinControl(2, 7), { twin: 4, anchor: 3 });
  assert.deepEqual(twinControl(4, 7), { twin: 2, anchor: 3 });
  assert.equal(twinControl(1, 7), null);
  assert.equal(twinControl(5, 7), null);
  assert.equal(twinControl(3, 7), null);
});

test("the mirrored control is opposite the dragged one at its own length", () => {
  close(mirroredControl([0, 0], [0, 2], [5, 0])!, [0, -5]);
  const placed = mirroredControl([1, 1], [4, 5], [1, 3])!; // dragged 5 away along (3, 4); twin keeps 2
  close(placed, [1 - 1.2, 1 - 1.6]);
  assert.equal(Math.abs(Math.hypot(placed[0] - 1, placed[1] - 1) - 2) < 1e-12, true);
  assert.equal(mirroredControl([1, 1], [1, 1], [2, 2]), null);
});

test("dragging a control keeps the joint smooth; without smooth it moves alone", () => {
  const path = chain();
  moveControl(path, 2, 9, 6, true); // straight above the anchor (9, 3)
  const p = pointsOf(path);
  close(p[2], [9, 6]);
  close(p[4], [9, 0]); // 3 below it: its length 3 kept, direction opposite
  close(p[3], [9, 3]); // the anchor stays
  const corner = chain();
  moveControl(corner, 2, 9, 6, false);
  close(pointsOf(corner)[4], [12, 3]);
});

test("the smooth joint stays collinear through the anchor for any drag", () => {
  const path = chain();
  for (const [x, y] of [[5, 7], [-2, 1], [10, -4], [9.5, 3.2]]) {
    moveControl(path, 4, x, y, true);
    const [c0, a, c1] = [pointsOf(path)[2], pointsOf(path)[3], pointsOf(path)[4]];
    const cross = (c0[0] - a[0]) * (c1[1] - a[1]) - (c0[1] - a[1]) * (c1[0] - a[0]);
    const dot = (c0[0] - a[0]) * (c1[0] - a[0]) + (c0[1] - a[1]) * (c1[1] - a[1]);
    assert.ok(Math.abs(cross) < 1e-9 && dot < 0, `not a smooth joint after a drag to ${x}, ${y}`);
  }
});

test("moving an anchor moves both its handles by the same offset", () => {
  const path = chain();
  movePoint(path, 3, 10, 5);
  const p = pointsOf(path);
  close(p[2], [7, 5]);
  close(p[4], [13, 5]);
  close(p[1], [3, 0]);
  close(p[5], [15, 0]);
});

test("interpolate reads a sampled curve between and beyond its samples", () => {
  assert.equal(interpolate([0, 1, 3], [0, 10, 30], 2), 20);
  assert.equal(interpolate([0, 1, 3], [0, 10, 30], -1), 0);
  assert.equal(interpolate([0, 1, 3], [0, 10, 30], 4), 30);
  assert.ok(Number.isNaN(interpolate([], [], 1)));
});

test("a quintic waypoint's tangent controls sit at scale x chord / 5 along its heading, both sides", async () => {
  const { tangentControl, tangentFromControl } = await import("../src/geometry.js");
  const { setTangentMagnitude, tangentMagnitude } = await import("../src/model.js");
  const path: PathDoc = { name: "q", builder: "quintic", waypoints: [[0, 0, 0], [10, 0, 90], [10, 20, 90]] };
  assert.equal(tangentMagnitude(path, 1, 1), 1.2 * 20); // the segment after: chord 20
  assert.equal(tangentMagnitude(path, 1, -1), 1.2 * 10); // the one before: chord 10
  assert.equal(tangentMagnitude(path, 0, -1), null);
  assert.equal(tangentMagnitude(path, 2, 1), null);
  const heading = Math.PI / 2;
  close(tangentControl(10, 0, heading, 24, 1), [10, 4.8]);
  close(tangentControl(10, 0, heading, 12, -1), [10, -2.4]);
  // dragging the control before the waypoint to (7, -4): heading along (3, 4), magnitude 5 x 5
  const back = tangentFromControl(10, 0, 7, -4, -1)!;
  close([back.heading, back.magnitude], [Math.atan2(4, 3), 25]);
  const ahead = tangentFromControl(10, 0, 13, 4, 1)!;
  close([ahead.heading, ahead.magnitude], [Math.atan2(4, 3), 25]);
  assert.equal(tangentFromControl(1, 1, 1, 1, 1), null);
  assert.equal(setTangentMagnitude(path, 1, -1, 25), true); // 25 over the chord 10
  assert.deepEqual(path.tangent_scales, [1.2, 2.5, 1.2]);
  assert.equal(tangentMagnitude(path, 1, 1), 2.5 * 20);
  const wpilib: PathDoc = { name: "w", builder: "quintic", interior: "wpilib", waypoints: [[0, 0, 0], [10, 0, 0]],
                            tangent_lengths: [8, 8] };
  assert.equal(tangentMagnitude(wpilib, 0, 1), 8);
  assert.equal(setTangentMagnitude(wpilib, 1, -1, 12.3456), true);
  assert.deepEqual(wpilib.tangent_lengths, [8, 12.346]);
  assert.equal(wpilib.tangent_scales, undefined);
});
