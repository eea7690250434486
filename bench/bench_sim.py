"""DrivetrainSim speed and agreement, side by side with WPILib's linear drivetrain model.

    .venv/bin/python bench/bench_sim.py [--quick]

Measures, through the Python binding: controller ticks per second (dt = 10 ms) when Python calls
DrivetrainSim.step once per tick, the same through the bulk DrivetrainSim.run (the loop in C++),
and the internal RK4 steps per second these imply; also with the traction limit on (a stiffer
model, so more internal steps per tick). The peer is robotpy-wpimath's
LinearSystemId.drivetrainVelocitySystem stepped with LinearSystem.calculateX (matrix exponential
per tick) on the same robot: its speed per tick from Python, and the largest wheel-speed
difference between the two models on a frictionless robot, where both describe the same linear
dynamics. Prints a markdown table of medians.
"""

from __future__ import annotations

import sys

import numpy as np

import tread
from timing import median_seconds

DT = 0.01


def voltage_profile(ticks: int) -> np.ndarray:
    t = np.arange(ticks) * DT
    return np.column_stack([6.0 + 5.0 * np.sin(1.3 * t), 6.0 - 5.0 * np.cos(0.7 * t)])


def frictionless_kitbot(**overrides) -> tread.DrivetrainParams:
    params = tread.DrivetrainParams.frc_kitbot(rolling_resistance=0.0, wheel_inertia=0.0, **overrides)
    motor = params.motor
    motor.free_current = 0.0  # WPILib's model has no friction torque: compare like with like
    params.motor = motor
    return params


def main(argv: list[str]) -> int:
    quick = "--quick" in argv
    ticks = 500 if quick else 3000
    repeats = 3 if quick else 7
    volts = voltage_profile(ticks)
    rows = []

    for label, params in [("VEX V5 preset", tread.DrivetrainParams.vex_v5("blue")),
                          ("FRC kitbot preset", tread.DrivetrainParams.frc_kitbot()),
                          ("FRC kitbot, traction limit 0.9",
                           tread.DrivetrainParams.frc_kitbot(traction_coefficient=0.9))]:
        sim = tread.DrivetrainSim(params)
        substeps = round(DT / sim.internal_step)

        def python_loop():
            sim.reset()
            step = sim.step
            for left, right in volts:
                step(float(left), float(right), DT)

        def bulk():
            sim.reset()
            sim.run(volts, DT)

        loop_s = median_seconds(python_loop, repeats)
        bulk_s = median_seconds(bulk, repeats)
        rows.append((label, sim.internal_step, ticks / loop_s, ticks / bulk_s,
                     ticks * substeps / bulk_s))

    # Peer: WPILib's linear velocity model of the same frictionless robot.
    from wpimath.system.plant import DCMotor, LinearSystemId

    params = frictionless_kitbot()
    m = params.motor
    peer_motor = DCMotor(m.nominal_voltage, m.stall_torque, m.stall_current, m.free_current,
                         m.free_speed, params.motors_per_side)
    plant = LinearSystemId.drivetrainVelocitySystem(peer_motor, params.mass, params.wheel_radius,
                                                    params.track_width / 2,
                                                    params.moment_of_inertia, params.gear_ratio)

    def peer_loop():
        x = np.zeros((2, 1))
        out = np.empty((ticks, 2))
        for i, (left, right) in enumerate(volts):
            x = plant.calculateX(x, np.array([[left], [right]]), DT)
            out[i] = np.ravel(x)
        return out

    peer_s = median_seconds(peer_loop, repeats)
    peer_speeds = peer_loop()
    sim = tread.DrivetrainSim(params)
    out = sim.run(volts, DT)
    r = params.wheel_radius
    ours = np.column_stack([out["left_wheel_angular_velocity"] * r, out["right_wheel_angular_velocity"] * r])
    max_diff = float(np.max(np.abs(ours - peer_speeds)))
    top = float(np.max(np.abs(peer_speeds)))

    print("## Drivetrain simulator\n")
    print(f"{ticks} controller ticks of {DT * 1000:.0f} ms, medians of {repeats} runs.\n")
    print("| model | internal step | ticks/s, Python step() loop | ticks/s, bulk run() | internal steps/s, bulk run() |")
    print("|---|---|---|---|---|")
    for label, h, loop_rate, bulk_rate, step_rate in rows:
        print(f"| tread {label} | {h * 1e6:.0f} µs | {loop_rate:,.0f} | {bulk_rate:,.0f} | {step_rate:,.0f} |")
    print(f"| wpimath drivetrainVelocitySystem + calculateX | exact (matrix exponential) | "
          f"{ticks / peer_s:,.0f} | - | - |")
    kitbot_loop = rows[1][2]
    print()
    print(f"tread step() loop / wpimath calculateX loop, ticks per second: "
          f"{kitbot_loop / (ticks / peer_s):.2f}x (kitbot preset).\n")
    print(f"Agreement on a frictionless kitbot (no free-current friction, wheel inertia 0): largest "
          f"wheel-speed difference from WPILib's linear model {max_diff:.2e} m/s over {ticks} ticks "
          f"(speeds up to {top:.2f} m/s).")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
