#!/usr/bin/python3
"""Technology scaling and SRAM models of the SpecVLA synthesis report.

Every constant states its source; docs/synth.md explains the method.

Scaling: Stillmaker & Baas, "Scaling equations for the accurate prediction of
CMOS device performance from 180 nm to 7 nm", Integration 58 (2017) 74-81.
Their area factors are a table per node pair; delay (cubic) and energy
(quadratic) are polynomials in the supply voltage per node. Their nodes are
180/130/90/65/45/32/20/16/14/10/7 nm: there is no 28 nm. We interpolate the
45 nm -> 28 nm factor geometrically between 32 nm and 20 nm, linear in
log(node): f(28) = f(32) * (f(20)/f(32))^t with t = ln(32/28)/ln(32/20).
The numbers below are as transcribed in the MIT-licensed tool
github.com/wromaszkan/nodeScale (UCLA NanoCAD), which implements the paper's
equations; we did not re-derive them from the paper's PDF.
"""
import math

# Area: Stillmaker & Baas area table, value_dst = value_src / A[dst][src]
_AREA_FROM_45 = {45: 1.0, 32: 1.0 / 2.2, 20: 1.0 / 4.7}

# Delay polynomial d(V) = a V^3 + b V^2 + c V + d; energy e(V) = a V^2 + b V + c.
# High-performance (HP) models for 45, 32 and 20 nm.
_DELAY = {45: (-501.6, 1567.0, -1619.0, 566.1), 32: (-1047.0, 2982.0, -2797.0, 873.5),
          20: (0.0, 34.63, -66.37, 41.15)}
_ENERGY = {45: (1.018, -0.3107, 0.1539), 32: (0.8367, -0.4341, 0.1701), 20: (0.373, -0.1582, 0.04104)}

# Supply voltages at which the factors are evaluated (assumption: the nominal
# supplies of the nodes in Stillmaker & Baas' tables, 1.0 V at 45 nm and 0.9 V
# at 32 and 20 nm; our liberty is characterised at NanGate's 1.1 V typical
# corner but its timing/energy are a model anyway, see gen_liberty.py).
VDD = {45: 1.0, 32: 0.9, 20: 0.9}


def _delay(node):
    a, b, c, d = _DELAY[node]
    v = VDD[node]
    return a * v ** 3 + b * v ** 2 + c * v + d


def _energy(node):
    a, b, c = _ENERGY[node]
    v = VDD[node]
    return a * v ** 2 + b * v + c


def _interp_28(f32, f20):
    t = math.log(32.0 / 28.0) / math.log(32.0 / 20.0)
    return f32 * (f20 / f32) ** t


def scale_factors(dst_nm=28):
    """Factors that multiply a 45 nm area / delay / energy to get the dst node's."""
    if dst_nm != 28:
        raise ValueError("only 45 nm -> 28 nm is implemented")
    d45 = _delay(45)
    e45 = _energy(45)
    return {
        "area": _interp_28(_AREA_FROM_45[32], _AREA_FROM_45[20]),
        "delay": _interp_28(_delay(32) / d45, _delay(20) / d45),
        "energy": _interp_28(_energy(32) / e45, _energy(20) / e45),
        "f32": {"area": _AREA_FROM_45[32], "delay": _delay(32) / d45, "energy": _energy(32) / e45},
        "f20": {"area": _AREA_FROM_45[20], "delay": _delay(20) / d45, "energy": _energy(20) / e45},
        "t": math.log(32.0 / 28.0) / math.log(32.0 / 20.0),
        "vdd": dict(VDD),
    }


# ---- SRAM -----------------------------------------------------------------
# Bit-cell areas (um^2) of published 6T SRAM cells:
#   45 nm: 0.346 um^2 (Intel 45 nm HKMG, Mistry et al., IEDM 2007)
#   28 nm: 0.127 um^2 (TSMC 28 nm high-density cell as publicly reported)
BITCELL_UM2 = {45: 0.346, 28: 0.127}
# Array efficiency (bit-cell area / macro area): assumption. CACTI-style macros of
# a few KB spend about half of their area on decoders, sense amplifiers and I/O;
# we take 0.5 for banks below 4 KB and 0.6 above (assumption, not CACTI output).
def array_efficiency(bank_bytes):
    return 0.5 if bank_bytes < 4096 else 0.6


# Read energy of a 64-bit access at 45 nm (Horowitz, "Computing's energy problem",
# ISSCC 2014): 8 KB 10 pJ, 32 KB 20 pJ, 1 MB 100 pJ. A least-squares power law
# E64 = a * KB^b through these three points (log-log) gives the energy of other
# bank sizes; below 8 KB it is an extrapolation. Writes are taken equal to reads.
_HOROWITZ = [(8.0, 10.0), (32.0, 20.0), (1024.0, 100.0)]


def _fit_power_law(points):
    xs = [math.log(k) for k, _ in points]
    ys = [math.log(e) for _, e in points]
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    a = math.exp(my - b * mx)
    return a, b


_E64_A, _E64_B = _fit_power_law(_HOROWITZ)
# Leakage per bit (assumption): 50 pW per bit at 45 nm (order of a low-leakage
# 6T cell, 10s of pA at 1 V); scaled like energy.
LEAK_W_PER_BIT_45 = 50e-12


def e64_pj_45(bank_bytes):
    return _E64_A * (bank_bytes / 1024.0) ** _E64_B


def sram(bytes_total, banks, read_bits_per_cycle, write_bits_per_cycle, freq_hz, sf):
    """Area (um^2) and power (W) of an SRAM buffer at 45 nm and scaled to 28 nm."""
    if bytes_total <= 0 or banks < 1:
        raise ValueError("SRAM needs a positive size and at least one bank")
    bank = bytes_total / banks
    eff = array_efficiency(bank)
    bits = bytes_total * 8
    area45 = bits * BITCELL_UM2[45] / eff
    area28 = bits * BITCELL_UM2[28] / eff
    e_bit_45 = e64_pj_45(bank) / 64.0 * 1e-12   # J per bit accessed
    dyn45 = (read_bits_per_cycle + write_bits_per_cycle) * e_bit_45 * freq_hz
    leak45 = bits * LEAK_W_PER_BIT_45
    return {"bytes": bytes_total, "banks": banks, "bank_bytes": bank, "array_efficiency": eff,
            "area45_um2": area45, "area28_um2": area28,
            "e_bit_pj_45": e_bit_45 * 1e12, "read_bits_per_cycle": read_bits_per_cycle,
            "write_bits_per_cycle": write_bits_per_cycle,
            "dyn45_w": dyn45, "leak45_w": leak45, "power45_w": dyn45 + leak45,
            "power28_w": (dyn45 + leak45) * sf["energy"]}


if __name__ == "__main__":
    sf = scale_factors()
    print(f"45->28 nm: area x{sf['area']:.4f} delay x{sf['delay']:.4f} energy x{sf['energy']:.4f}")
    print(f"  32 nm: {sf['f32']}, 20 nm: {sf['f20']}, t = {sf['t']:.4f}")
    print(f"SRAM E64(45 nm) = {_E64_A:.3f} pJ * KB^{_E64_B:.4f}")
