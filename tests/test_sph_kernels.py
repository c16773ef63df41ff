"""Kernel moments and a plain-numpy twin of every neighbour loop of fsiwave.sph, on small random sets."""


import numpy as np
import pytest

from fsiwave.sph import BODY, FLUID, MOVING, WALL
from fsiwave.sph import equations as eq
from fsiwave.sph.kernels import CUBIC, WENDLAND, kernel_f, kernel_sigma, kernel_w
from fsiwave.sph.neighbours import Grid, NeighbourLists

# ---------------------------------------------------------------- reference kernels typed from the literature


def w_ref(r, h, kern, dim):
    """Wendland C2 (Dehnen & Aly 2012, table 1) and cubic B-spline (Monaghan 1992), support 2h."""
    q = r / h
    if kern == WENDLAND:
        s = 7 / (4 * np.pi * h**2) if dim == 2 else 21 / (16 * np.pi * h**3)
        return s * np.where(q < 2, (1 - q / 2) ** 4 * (2 * q + 1), 0.0)
    s = 10 / (7 * np.pi * h**2) if dim == 2 else 1 / (np.pi * h**3)
    return s * np.where(q < 1, 1 - 1.5 * q**2 + 0.75 * q**3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0))


def dwdr_ref(r, h, kern, dim, eps=1e-7):
    return (w_ref(r + eps, h, kern, dim) - w_ref(r - eps, h, kern, dim)) / (2 * eps)


def lattice(dim, n=6):
    r = np.arange(-n, n + 1, dtype=float)
    g = np.meshgrid(*([r] * dim), indexing="ij")
    return np.stack([a.ravel() for a in g], axis=1)


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("kern", [WENDLAND, CUBIC])
def test_kernel_matches_formula_and_integrates_to_one(dim, kern):
    h = 0.37
    r = np.linspace(0.0, 2.2 * h, 57)[1:]
    fast = np.array([kernel_sigma(kern, dim, h) * kernel_w(x / h, kern) for x in r])
    np.testing.assert_allclose(fast, w_ref(r, h, kern, dim), rtol=1e-12, atol=1e-14)
    grad = np.array([kernel_sigma(kern, dim, h) / h**2 * kernel_f(x / h, kern) * x for x in r])
    inside = r < 2 * h - 1e-6
    np.testing.assert_allclose(grad[inside], dwdr_ref(r, h, kern, dim)[inside], rtol=1e-5, atol=1e-6)
    # continuous normalisation: integral of W over space = 1
    rr = np.linspace(0, 2 * h, 20001)
    shell = 2 * np.pi * rr if dim == 2 else 4 * np.pi * rr**2
    assert np.trapezoid(w_ref(rr, h, kern, dim) * shell, rr) == pytest.approx(1.0, abs=1e-6)
    assert np.trapezoid(np.array([kernel_sigma(kern, dim, h) * kernel_w(x / h, kern) for x in rr]) * shell,
                        rr) == pytest.approx(1.0, abs=1e-6)


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("kern", [WENDLAND, CUBIC])
def test_lattice_moments(dim, kern):
    """On a unit lattice (V = 1) with h = 2 dx: sum V W = 1, sum V grad W = 0, -sum V x grad_x W = 1."""
    h = 2.0
    X = lattice(dim)
    r = np.linalg.norm(X, axis=1)
    sig = kernel_sigma(kern, dim, h)
    w = np.array([sig * kernel_w(x / h, kern) for x in r])
    f = np.array([sig / h**2 * kernel_f(x / h, kern) for x in r])
    assert w.sum() == pytest.approx(1.0, abs=2e-3)
    # grad_i W(r_i - r_j) with r_i = 0, r_j = X: F * (-X); antisymmetric pairs cancel exactly
    grad = f[:, None] * (-X)
    np.testing.assert_allclose(grad.sum(axis=0), 0.0, atol=1e-12)
    # sum_j V_j (x_j - x_i) d/dx_i W_ij = 1 (consistency of the gradient)
    assert (X[:, 0] * grad[:, 0]).sum() == pytest.approx(1.0, abs=2e-3)


def test_gradient_antisymmetry():
    rng = np.random.default_rng(1)
    h = 0.1
    for dim in (2, 3):
        for kern in (WENDLAND, CUBIC):
            for _ in range(20):
                rij = rng.uniform(-0.2, 0.2, dim)
                r = np.linalg.norm(rij)
                f = kernel_sigma(kern, dim, h) / h**2 * kernel_f(r / h, kern)
                gi = f * rij          # grad_i W(r_i - r_j)
                gj = f * (-rij)       # grad_j W(r_j - r_i)
                np.testing.assert_allclose(gi, -gj)


# ---------------------------------------------------------------- naive twins of the neighbour loops


def tait(rho, rho0, c0, gamma):
    return rho0 * c0**2 / gamma * ((rho / rho0) ** gamma - 1)


def tait_inv(p, rho0, c0, gamma):
    return rho0 * np.maximum(1 + p * gamma / (rho0 * c0**2), 1e-3) ** (1 / gamma)


def naive_pairs(x, period, cut):
    """All ordered pairs (i, j), i != j, within ``cut`` with minimum-image separations r_ij."""
    d = x[:, None, :] - x[None, :, :]
    for a in range(x.shape[1]):
        if period[a] > 0:
            d[..., a] -= period[a] * np.round(d[..., a] / period[a])
    r = np.linalg.norm(d, axis=2)
    mask = (r < cut) & ~np.eye(len(x), dtype=bool)
    return d, r, mask


def random_scene(dim, n=300, seed=0):
    rng = np.random.default_rng(seed)
    L = np.array([1.0, 0.8, 0.9][:dim])
    x = rng.uniform(0, 1, (n, dim)) * L
    u = rng.uniform(size=n)
    kind = np.select([u < 0.7, u < 0.8, u < 0.9], [FLUID, WALL, MOVING], BODY).astype(np.int32)
    v = rng.normal(0, 0.3, (n, dim))
    rho = 1000 * (1 + rng.normal(0, 0.005, n))
    m = rho * 0.02**dim * rng.uniform(0.9, 1.1, n)
    accw = rng.normal(0, 0.5, (n, dim))
    period = np.zeros(3)
    period[0] = L[0]
    if dim == 3:
        period[2] = L[2]
    return x, v, rho, m, kind, accw, L, period


@pytest.mark.parametrize("dim, kern, slip, body_slip", [(2, WENDLAND, 0, 0), (2, CUBIC, 0, 0), (3, WENDLAND, 0, 0),
                                                        (3, CUBIC, 0, 0), (2, WENDLAND, 1, 1), (3, WENDLAND, 1, 1),
                                                        (2, WENDLAND, 0, 1), (3, CUBIC, 1, 0)])
def test_fast_loops_match_naive_twin(dim, kern, slip, body_slip):
    x, v, rho, m, kind, accw, L, period = random_scene(dim, n=250 if dim == 2 else 400, seed=dim + 3 * kern)
    n = len(x)
    h = 0.06
    rho0, c0, gamma, alpha, nu, delta = 1000.0, 15.0, 7.0, 0.05, 1e-3, 0.1
    g = np.array([0.0, -9.81, 0.0])
    periodic = [True, False, True][:dim]
    grid = Grid([0.0] * dim, list(L), periodic, 2 * h * 1.1, dim)
    nbl = NeighbourLists(grid, n)
    X = np.zeros((n, 3))
    X[:, :dim] = x
    V = np.zeros((n, 3))
    V[:, :dim] = v
    A = np.zeros((n, 3))
    A[:, :dim] = accw
    order, bad = nbl.sort_keys(X)
    assert bad == -1
    X, V, A, rho, m, kind = X[order], V[order], A[order], rho[order], m[order], kind[order]
    nbl.build_lists(X, kind)
    rho_t = rho - 1000.0 * (1 + 9.81 * (0.0 - X[:, 1]) / c0**2)
    dt = 1e-4
    # fast loops
    rho_new = np.zeros(n)
    p = np.zeros(n)
    drho = np.zeros(n)
    eq.continuity_pass(X, V, rho, 1.0 / rho, rho_t, m, kind, nbl.nb_start, nbl.nb_list, grid.period, dt, h, kern, dim,
                       delta, c0, 0, rho0, gamma, rho_new, p, drho, np.zeros((n, 10)))
    rho_w = rho_new.copy()
    v_visc = np.zeros((n, 3))
    irho = np.zeros(n)
    eq.wall_pass(X, V, V, rho_w, p, kind, A, nbl.nb_start, nbl.nb_list, grid.period, h, kern, dim, g, slip, body_slip, 0,
                 rho0, c0, gamma, v_visc, irho)
    a = np.zeros((n, 3))
    eq.momentum_pass(X, v_visc, irho, p, m, kind, nbl.nb_start, nbl.nb_list, grid.period, h, kern, dim, g,
                     alpha, nu, c0, slip, body_slip, a, np.zeros((n, 10)))
    force = np.zeros((n, 3))
    force_visc = np.zeros((n, 3))
    eq.boundary_force_pass(X, v_visc, irho, p, m, kind, nbl.nb_start, nbl.nb_list, grid.period, h, kern, dim,
                           alpha, nu, c0, slip, body_slip, force, force_visc, 1.0)

    # naive twin
    xs = X[:, :dim]
    vs = V[:, :dim]
    fl = kind == FLUID
    d, r, mask = naive_pairs(xs, grid.period[:dim], 2 * h)
    dW = dwdr_ref(r, h, kern, dim)
    Fm = np.where(mask, dW / np.where(r > 0, r, 1), 0.0)
    # continuity at mid-step separations
    u = vs[:, None, :] - vs[None, :, :]
    dm = d - 0.5 * dt * u
    rm = np.linalg.norm(dm, axis=2)
    Fmid = np.where(~np.eye(n, dtype=bool) & (rm < 2 * h), dwdr_ref(rm, h, kern, dim) / np.where(rm > 0, rm, 1), 0)
    Vj = m / rho
    div = (Vj[None, :] * Fmid * np.einsum("ijk,ijk->ij", u, dm)).sum(axis=1)
    dif = (((rho_t[None, :] - rho_t[:, None]) * Fmid * Vj[None, :]) * fl[None, :]).sum(axis=1)
    rate = rho * div - 2 * delta * h * c0 * dif
    np.testing.assert_allclose(drho[fl], rate[fl], rtol=1e-6, atol=1e-6 * np.abs(rate).max())
    rho_n = np.where(fl, rho + dt * rate, rho)
    p_n = tait(rho_n, rho0, c0, gamma)
    np.testing.assert_allclose(p[fl], p_n[fl], rtol=1e-9, atol=1e-6)
    # Adami wall state from fluid neighbours
    W = np.where(mask, w_ref(r, h, kern, dim), 0.0) * fl[None, :]
    sw = W.sum(axis=1)
    has = sw > 1e-12
    pw = ((W * p_n[None, :]).sum(1) + np.einsum("ik,ik->i", g[None, :dim] - accw_sorted(A, dim),
                                                 (W[:, :, None] * rho_n[None, :, None] * d).sum(1))) / np.where(has, sw, 1)
    wall = ~fl
    np.testing.assert_allclose(p[wall & has], pw[wall & has], rtol=1e-9, atol=1e-6)
    rho_full = np.where(fl, rho_n, np.where(has, tait_inv(np.where(has, pw, 0), rho0, c0, gamma), rho0))
    p_full = np.where(fl, p_n, np.where(has, pw, 0.0))
    vvis = np.where((wall & has)[:, None], 2 * vs - (W[:, :, None] * vs[None, :, :]).sum(1) / np.where(has, sw, 1)[:, None], vs)
    # free slip (BODY particles: body_slip, other walls: slip): the wall keeps its own velocity and has
    # no viscous interaction
    free = wall & (np.where(kind == BODY, body_slip, slip) == 1)
    vvis = np.where(free[:, None], vs, vvis)
    np.testing.assert_allclose(v_visc[:, :dim], vvis, rtol=1e-9, atol=1e-9)
    # momentum on fluid
    pres = -m[None, :] * (p_full[:, None] + p_full[None, :]) / (rho_full[:, None] * rho_full[None, :])
    uv = vvis[:, None, :] - vvis[None, :, :]
    ur = np.einsum("ijk,ijk->ij", uv, d)
    eta2 = 0.01 * h * h
    inv_rho_bar = 0.5 * (1 / rho_full[:, None] + 1 / rho_full[None, :])
    pi_ = np.where(ur < 0, -alpha * h * c0 * ur / (r**2 + eta2) * inv_rho_bar, 0.0)
    visc = (~free[:, None] & ~free[None, :]).astype(float)
    pi_ = pi_ * visc
    pair_a = ((pres - m[None, :] * pi_) * Fm)[:, :, None] * d
    lam = visc * m[None, :] * nu * (rho_full[:, None] + rho_full[None, :]) / (rho_full[:, None] * rho_full[None, :]) * Fm * r**2 / (r**2 + eta2)
    pair_a = pair_a + lam[:, :, None] * uv
    acc = pair_a.sum(axis=1) + g[:dim]
    scale = np.abs(acc[fl]).max()
    np.testing.assert_allclose(a[fl, :dim], acc[fl], rtol=1e-7, atol=1e-8 * scale)
    # force on MOVING/BODY particles = - sum over fluid neighbours of m_f * (pair acceleration of f due to w)
    mov = (kind == MOVING) | (kind == BODY)
    fw = -(m[:, None, None] * pair_a * (fl[:, None] & mov[None, :])[:, :, None]).sum(axis=0)
    np.testing.assert_allclose(force[mov, :dim], fw[mov], rtol=1e-7, atol=1e-8 * np.abs(fw).max())
    # its viscous part alone (artificial and laminar), which acts through the wall velocity of the viscous terms
    pair_visc = (-m[None, :] * pi_ * Fm)[:, :, None] * d + lam[:, :, None] * uv
    fv = -(m[:, None, None] * pair_visc * (fl[:, None] & mov[None, :])[:, :, None]).sum(axis=0)
    if not np.all(free[mov]):  # some moving wall is no-slip: its viscous force is there to be checked
        assert np.abs(fv[mov]).max() > 1e-6 * np.abs(fw).max()
    np.testing.assert_allclose(force_visc[mov, :dim], fv[mov], rtol=1e-7, atol=1e-8 * np.abs(fw).max())
    assert not np.any(force_visc[~mov])


def accw_sorted(A, dim):
    return A[:, :dim]


def test_counting_sort_and_lists_cover_all_pairs():
    x, v, rho, m, kind, accw, L, period = random_scene(2, n=500, seed=7)
    n = len(x)
    cut = 0.13
    grid = Grid([0.0, 0.0], list(L), [True, False], cut, 2)
    nbl = NeighbourLists(grid, n)
    X = np.zeros((n, 3))
    X[:, :2] = x
    order, _ = nbl.sort_keys(X)
    X, kind = X[order], kind[order]
    assert np.all(np.diff(nbl.keys[order]) >= 0)
    nbl.build_lists(X, kind)
    _, r, mask = naive_pairs(X[:, :2], grid.period[:2], cut)
    for i in range(n):
        lst = set(nbl.nb_list[nbl.nb_start[i]:nbl.nb_start[i + 1]].tolist())
        want = set(np.flatnonzero(mask[i] & ((kind == FLUID) | (kind[i] == FLUID))).tolist())
        assert lst == want, i


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("kernel, kern", [("wendland", WENDLAND), ("cubic", CUBIC)])
def test_lattice_gradient_moment_matches_reference_sum(dim, kernel, kern):
    from fsiwave.sph import SPHParams

    dx = 0.02
    for hf in (1.3, 1.5, 2.0):
        kw = {} if dim == 2 else dict(gravity=(0, -9.81, 0), domain_min=(0, 0, 0), domain_max=(1, 1, 1),
                                      periodic=(False, False, False))
        prm = SPHParams(dim=dim, dx=dx, h_factor=hf, kernel=kernel, **kw)
        X = lattice(dim, n=6) * dx
        r = np.linalg.norm(X, axis=1)
        inside = (r > 0) & (r < 2 * hf * dx)
        dwdx_i = np.zeros(len(X))  # d/dx_i W(|r_i - r_j|) at r_i = 0, r_j = X
        dwdx_i[inside] = dwdr_ref(r[inside], hf * dx, kern, dim) * (-X[inside, 0]) / r[inside]
        ref = float(np.sum(dx**dim * X[:, 0] * dwdx_i))
        assert prm.lattice_gradient_moment == pytest.approx(ref, rel=1e-5)
    assert SPHParams(dim=2, dx=dx, h_factor=1.3).lattice_gradient_moment == pytest.approx(0.974, abs=1e-3)
