import { test } from "node:test";
import assert from "node:assert/strict";
import {
  PathDoc, addZone, appendPoint, defaultZoneSpeed, deletePoint, insertPoint, movePoint, nearestSegment, pointsOf, removeZone,
  zonesOf,
} from "../src/model.js";

const quintic = (): PathDoc => ({ name: "q", builder: "quintic", waypoints: [[0, 0, 0], [10, 0, 90], [20, 10, 0]],
                                  tangent_scales: [1, 2, 3] });
const bezier = (): PathDoc => ({ name: "b", builder: "bezier",
                                 control_points: [[0, 0], [3, 0], [6, 3], [9, 3], [12, 3], [15, 0], [18, 0]] });

test("moving a quintic waypoint keeps its heading", () => {
  const path = quintic();
  movePoint(path, 1, 11, 2);
  assert.deepEqual(path.waypoints![1], [11, 2, 90]);
});

test("moving a Bezier anchor carries its controls; moving a control moves it alone", () => {
  const path = bezier();
  movePoint(path, 3, 10, 5);
  assert.deepEqual(pointsOf(path).slice(2, 5), [[7, 5], [10, 5], [13, 5]]);
  movePoint(path, 1, 4, 1);
  assert.deepEqual(pointsOf(path).slice(0, 3), [[0, 0], [4, 1], [7, 5]]);
});

test("insert, append and delete keep per-waypoint lists in step", () => {
  const path = quintic();
  assert.equal(insertPoint(path, 0, 5, 1, 45), 1);
  assert.deepEqual(path.waypoints![1], [5, 1, 45]);
  assert.deepEqual(path.tangent_scales, [1, 1, 2, 3]);
  assert.equal(appendPoint(path, 30, 10, 0), 4);
  assert.deepEqual(path.tangent_scales, [1, 1, 2, 3, 3]);
  assert.equal(deletePoint(path, 2), true);
  assert.deepEqual(path.waypoints!.map((p) => p[0]), [0, 5, 20, 30]);
  assert.deepEqual(path.tangent_scales, [1, 1, 3, 3]);
  const two: PathDoc = { name: "t", builder: "quintic", waypoints: [[0, 0, 0], [1, 0, 0]] };
  assert.equal(deletePoint(two, 0), false);
});

test("a Bezier chain grows and shrinks by whole segments (anchor and two controls)", () => {
  const path = bezier();
  assert.equal(insertPoint(path, 0, 4, 2), 3);
  assert.equal(pointsOf(path).length, 10);
  assert.deepEqual(pointsOf(path)[3], [4, 2]);
  assert.equal(appendPoint(path, 30, 0), 12);
  assert.equal(pointsOf(path).length, 13);
  assert.equal(deletePoint(path, 1), false, "a control is not deleted alone");
  assert.equal(deletePoint(path, 3), true);
  assert.equal(pointsOf(path).length, 10);
  assert.equal(pointsOf(path).length % 3, 1);
});

test("the nearest segment to insert into", () => {
  const path = quintic();
  assert.deepEqual(nearestSegment(path, 5, 1), { after: 0, distance: 1 });
  assert.equal(nearestSegment(path, 16, 6).after, 1);
  assert.equal(nearestSegment(bezier(), 14, 2).after, 3);
});

test("velocity zones: added in either drag direction, removed with their empty constraints", () => {
  const path = quintic();
  assert.equal(addZone(path, 30, 10, 20), 0);
  assert.deepEqual(zonesOf(path), [{ start: 10, end: 30, max_velocity: 20 }]);
  assert.equal(addZone(path, -5, 4, 10), 1);
  assert.deepEqual(zonesOf(path)[1], { start: 0, end: 4, max_velocity: 10 });
  assert.equal(addZone(path, 7, 7, 10), -1);
  removeZone(path, 0);
  removeZone(path, 0);
  assert.deepEqual(zonesOf(path), []);
  assert.equal(path.constraints, undefined);
  const kept: PathDoc = { ...quintic(), constraints: { max_velocity: 40 } };
  addZone(kept, 1, 2, 3);
  removeZone(kept, 0);
  assert.deepEqual(kept.constraints, { max_velocity: 40 });
  assert.equal(defaultZoneSpeed({ format: "tread-route", version: 1, paths: [], constraints: { max_velocity: 60 } }, kept), 20);
  assert.equal(defaultZoneSpeed({ format: "tread-route", version: 1, paths: [], constraints: { max_velocity: 60 } }, quintic()), 30);
});

test("a quintic path without tangent_scales has WPILib's 1.2 at every waypoint; setting one fills the rest", async () => {
  const { DEFAULT_TANGENT_SCALE, setTangentScale, tangentScaleOf } = await import("../src/model.js");
  const path: PathDoc = { name: "q", builder: "quintic", waypoints: [[0, 0, 0], [10, 0, 90], [20, 10, 0]] };
  assert.equal(DEFAULT_TANGENT_SCALE, 1.2);
  assert.equal(tangentScaleOf(path, 1), 1.2);
  assert.equal(setTangentScale(path, 1, 2.5), true);
  assert.deepEqual(path.tangent_scales, [1.2, 2.5, 1.2]);
  assert.equal(setTangentScale(path, 1, 0), false);
  const wpilib: PathDoc = { name: "w", builder: "quintic", interior: "wpilib", waypoints: [[0, 0, 0], [1, 0, 0]],
                            tangent_lengths: [1, 1] };
  assert.equal(setTangentScale(wpilib, 0, 2), false);
  assert.equal(wpilib.tangent_scales, undefined);
  insertPoint(path, 0, 5, 0, 0);
  assert.deepEqual(path.tangent_scales, [1.2, 1.2, 2.5, 1.2]);
});

test("markers: add by distance, re-anchor keeping the place, rename, remove", async () => {
  const m = await import("../src/model.js");
  const path: PathDoc = { name: "q", builder: "quintic", waypoints: [[0, 0, 0], [10, 0, 0]] };
  assert.equal(m.uniqueMarkerName(path), "marker");
  assert.equal(m.addMarker(path, "marker", 4), 0);
  assert.equal(m.uniqueMarkerName(path), "marker2");
  assert.deepEqual(path.markers, [{ name: "marker", s: 4 }]);
  assert.equal(m.anchorOf(m.markersOf(path)[0]), "s");
  const place = { s: 4, t: 1.5 };
  m.setMarkerAnchor(path, 0, "before_end_s", m.anchorValue("before_end_s", place, 10, 3));
  assert.deepEqual(path.markers, [{ name: "marker", before_end_s: 6 }]);
  m.setMarkerAnchor(path, 0, "before_end_t", m.anchorValue("before_end_t", place, 10, 3));
  assert.deepEqual(path.markers, [{ name: "marker", before_end_t: 1.5 }]);
  assert.equal(m.anchorValue("t", place, 10, 3), 1.5);
  assert.equal(m.anchorValue("before_end_s", { s: 11, t: 0 }, 10, 3), 0); // never negative
  m.removeMarker(path, 0);
  assert.equal("markers" in path, false);
});
