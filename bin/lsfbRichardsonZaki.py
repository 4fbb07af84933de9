"""The paper's bed relations, in one place for every script: the Richardson-Zaki
porosity (eq. 1) with the Khan & Richardson (1989) index n, the comparison line of
the validation studies; and eqs. (35)-(37): the fluidized bed's pressure drop and
its porosity from the bed height and from the pressure slope.

    U/U0 = eps^n,   n = (4.8 + 2.4 x)/(1 + x),
    x = 0.043 Ar^0.57 (1 - 2.4 (d/D)^0.27),  Ar = rho_f (rho_p - rho_f) g d^3 / mu^2

U0 is the measured terminal velocity (Table 2).  BEDS holds the paper's particles
(Table 2/4) for the comparison lines; a case's own values come from the case (its
particles, constant/transportProperties), never from here.
"""
import math

G = 9.81
RHO_F = 996.78      # kg/m3, Table 4
MU = 8.352e-4       # Pa s, Table 4
D_COLUMN = 0.10     # m

BEDS = {
    # Table 2 / Table 4; flow rates of Table 3 (L/min) and their count
    "alginate": dict(rhoP=1029.0, dp=2.66e-3, M=1.1, U0=0.0303, N=107960, Q=(2.0, 5.0), nQ=7),
    "alumina": dict(rhoP=3586.0, dp=3.09e-3, M=4.0, U0=0.4802, N=72400, Q=(40.0, 75.0), nQ=8),
}


def area(D=D_COLUMN):
    return math.pi * D**2 / 4


def archimedes(rhoP, dp, rhoF=RHO_F, mu=MU):
    return rhoF * (rhoP - rhoF) * G * dp**3 / mu**2


def khan_richardson_n(rhoP, dp, D=D_COLUMN):
    x = 0.043 * archimedes(rhoP, dp)**0.57 * (1 - 2.4 * (dp / D)**0.27)
    return (4.8 + 2.4 * x) / (1 + x)


def superficial_velocity(Q_lpm, D=D_COLUMN):
    return Q_lpm / 60e3 / area(D)


def porosity(bed, Q_lpm):
    b = BEDS[bed]
    n = khan_richardson_n(b["rhoP"], b["dp"])
    return (superficial_velocity(Q_lpm) / b["U0"])**(1.0 / n)


def eq35(M, rhoP, A, rhoF=RHO_F, g=G):
    """Eq. (35), the total pressure drop of a fully fluidized bed: its
    buoyant weight per cross-section, -dp = M (rho_p - rho_f) g / (rho_p A)."""
    return M * (rhoP - rhoF) * g / (rhoP * A)


def eq36(M, rhoP, A, H):
    """Eq. (36), the bed porosity from its height H: eps = 1 - M / (rho_p A H)."""
    return 1 - M / (rhoP * A * H)


def eq37(slope, rhoP, rhoF=RHO_F, g=G):
    """Eq. (37), the bed porosity from the pressure slope -dp/dz in its body:
    eps = 1 - (-dp/dz) / ((rho_p - rho_f) g)."""
    return 1 - slope / ((rhoP - rhoF) * g)


def pressure_drop(bed, M=None, rhoF=RHO_F):
    """Eq. (35) for one of the paper's beds (Table 4 mass, 0.1 m column)."""
    b = BEDS[bed]
    M = b["M"] if M is None else M
    return eq35(M, b["rhoP"], area(), rhoF)


def flow_rates(bed):
    b = BEDS[bed]
    q0, q1 = b["Q"]
    return [q0 + (q1 - q0) * k / (b["nQ"] - 1) for k in range(b["nQ"])]


if __name__ == "__main__":
    for bed in BEDS:
        print(f"{bed}: n_KR = {khan_richardson_n(BEDS[bed]['rhoP'], BEDS[bed]['dp']):.4f}, "
              f"eq. (35) dp = {pressure_drop(bed):.2f} Pa")
        for Q in flow_rates(bed):
            print(f"  Q = {Q:5.2f} L/min  U/U0 = {superficial_velocity(Q) / BEDS[bed]['U0']:.4f}"
                  f"  eps_RZ = {porosity(bed, Q):.4f}")
