"""Smooth tank motions for the scripts and tests that drive the FMU: each returns a function of
time giving (value, rate, acceleration), to set as an input with its two derivatives."""
import math


def ramped_harmonic(amplitude, omega, ramp):
    """amplitude r(t) sin(omega t), r rising as sin^2 from 0 to 1 over `ramp` seconds (so that
    a start from rest hardly excites free sloshing)."""
    def motion(t):
        if t < ramp:
            q = math.pi / (2 * ramp)
            r, dr, ddr = math.sin(q * t) ** 2, q * math.sin(2 * q * t), 2 * q * q * math.cos(2 * q * t)
        else:
            r, dr, ddr = 1.0, 0.0, 0.0
        s, c = math.sin(omega * t), math.cos(omega * t)
        return (amplitude * r * s, amplitude * (dr * s + r * omega * c),
                amplitude * (ddr * s + 2 * dr * omega * c - r * omega * omega * s))
    return motion


def burst(amplitude, omega, duration):
    """amplitude sin^2(pi t / duration) sin(omega t) for t < duration, then rest: starts and ends
    at rest with zero rate, and leaves the mode at omega ringing freely."""
    def motion(t):
        if t >= duration:
            return (0.0, 0.0, 0.0)
        q = math.pi / duration
        e, de, dde = 0.5 * (1 - math.cos(2 * q * t)), q * math.sin(2 * q * t), 2 * q * q * math.cos(2 * q * t)
        s, c = math.sin(omega * t), math.cos(omega * t)
        return (amplitude * s * e, amplitude * (omega * c * e + s * de),
                amplitude * (-omega * omega * s * e + 2 * omega * c * de + s * dde))
    return motion
