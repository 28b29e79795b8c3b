"""Posterior of time constants given a twitch and a tetanus recording, sampled with emcee.

Model: each recording's samples are the model's normalised SE force plus independent Gaussian noise with a scale
σ of its own (estimated with the time constants). Priors (weakly informative, stated in docs/scale.md): each free
time constant log-normal around the base value, ln τ ~ N(ln τ_base, (ln 10)²), truncated to [1 ms, 500 ms] (the
bounds of the least-squares fit); each σ log-uniform on [10⁻⁴, 1] (in units of the tetanic rise). Walkers start
in a small ball around the least-squares optimum; every step evaluates all walkers' proposals in one
``simulate_batch`` per protocol (``vectorize=True``). Sampling runs until the chain is at least 50 integrated
autocorrelation times long (emcee's criterion) or the step budget is spent; an unconverged chain is reported as
such, never summarised as if it were converged.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..parameters import ParameterError, preset

LOW, HIGH = 1e-3, 0.5  # s, bounds of the time constants
SIGMA_LOW, SIGMA_HIGH = 1e-4, 1.0
PRIOR_SD = math.log(10.0)


@dataclass
class Posterior:
    """Posterior summary: means, SDs, 95 % credible intervals, ESS and autocorrelation time per parameter."""

    names: list  # free time constants, then sigma_twitch, sigma_tetanus
    samples: np.ndarray  # (n, k) flattened post-burn-in samples in natural units (s)
    mean: dict
    sd: dict
    interval: dict  # name -> (2.5 %, 97.5 %)
    ess: dict
    autocorr: dict  # steps
    steps: int
    walkers: int
    acceptance: float
    converged: bool
    message: str
    least_squares: dict = field(default_factory=dict)

    def summary(self):
        lines = [f"posterior: {self.walkers} walkers x {self.steps} steps, acceptance {self.acceptance:.2f}; "
                 f"{self.message}"]
        for n in self.names:
            lo, hi = self.interval[n]
            lines.append(f"  {n} = {self.mean[n]:.6g} (SD {self.sd[n]:.3g}; 95 % CI {lo:.6g} – {hi:.6g}; "
                         f"ESS {self.ess[n]:.0f}; autocorrelation {self.autocorr[n]:.1f} steps)")
        return "\n".join(lines)


class BatchPredictor:
    """Normalised model force of a twitch/tetanus pair for many time-constant sets at once (simulate_batch)."""

    def __init__(self, twitch, tetanus, params="human-quadriceps", model="cafaxc", free=("tau_deact", "tau_fac",
                                                                                         "tau_def"), settings=None):
        from ..inputs import Pulse, Step
        from ..settings import DEFAULT_SETTINGS

        self.base = preset(params)
        self.settings = DEFAULT_SETTINGS if settings is None else settings
        self.model = model
        self.free = list(free)
        self.data = {"twitch": twitch, "tetanus": tetanus}
        self.protocols = {"twitch": Pulse(), "tetanus": Step()}
        self.grids = {k: np.union1d([0.0], t[t >= 0]) for k, (t, _) in self.data.items()}

    def __call__(self, values):
        """(m, k) time constants (s) -> {recording: (m, n_samples)} normalised force (NaN rows where a run failed)."""
        from ..simulation import simulate_batch

        import numba

        values = np.atleast_2d(values)
        runs = {}
        threads = numba.get_num_threads()
        # a few dozen walkers are less work than waking numba's thread pool (much less on a loaded machine)
        numba.set_num_threads(1 if values.shape[0] < 256 else threads)
        try:
            for name, exc in self.protocols.items():
                b = simulate_batch(self.model, self.base, exc, vary={n: values[:, j] for j, n in enumerate(self.free)},
                                   t_out=self.grids[name], failures="record", settings=self.settings)
                runs[name] = b.F_se
        finally:
            numba.set_num_threads(threads)
        ref = runs["tetanus"]
        span = ref.max(axis=1) - ref[:, 0]
        span = np.where(span > 0, span, np.nan)
        out = {}
        for name, (t, _) in self.data.items():
            grid, F = self.grids[name], runs[name]
            f = np.array([np.interp(t, grid, F[i], left=F[i, 0]) for i in range(F.shape[0])])
            out[name] = (f - ref[:, :1]) / span[:, None]
        return out


def _log_prior(theta, log_base):
    k = log_base.size
    z = theta[:, :k]
    s = theta[:, k:]
    inside = np.all((z >= math.log(LOW)) & (z <= math.log(HIGH)), axis=1) & np.all(
        (s >= math.log(SIGMA_LOW)) & (s <= math.log(SIGMA_HIGH)), axis=1)
    lp = -0.5 * np.sum(((z - log_base) / PRIOR_SD) ** 2, axis=1)  # log-uniform σ: flat in ln σ
    return np.where(inside, lp, -np.inf)


def sample_posterior(twitch, tetanus, params="human-quadriceps", model="cafaxc",
                     free=("tau_deact", "tau_fac", "tau_def"), walkers=None, max_steps=6000, check_every=500,
                     seed=0, start=None, settings=None):
    """Sample the posterior of ``free`` (and the two noise scales) given normalised (t, F_rel) recordings.

    ``start``: least-squares values {name: s} to centre the walkers on (default: fitted here with one start);
    ``settings``: the `NumericalSettings` of the simulated runs (default: the defaults).
    Returns a `Posterior`; ``converged`` is False if the chain stayed shorter than 50 autocorrelation times.
    """
    import emcee

    from ..fitting.traces import TIME_CONSTANTS, fit_time_constants

    for name in free:
        if name not in TIME_CONSTANTS:
            raise ParameterError(f"'{name}' is not a time constant; choose from {', '.join(TIME_CONSTANTS)}")
    for label, v in (("max_steps", max_steps), ("check_every", check_every)):
        if not (isinstance(v, int) and v >= 100):
            raise ParameterError(f"'{label}' must be an integer of at least 100, got {v!r}")
    base = preset(params)
    free = list(free)
    predictor = BatchPredictor(twitch, tetanus, base, model, free, settings)
    if start is None:
        fit = fit_time_constants(twitch, tetanus, base, model, tuple(free), starts=1, settings=predictor.settings)
        start = fit.values
    resid = predictor(np.array([[start[n] for n in free]]))
    sig0 = [max(float(np.sqrt(np.nanmean((resid[k][0] - y) ** 2))), 2 * SIGMA_LOW)
            for k, (_, y) in (("twitch", twitch), ("tetanus", tetanus))]
    log_base = np.log([getattr(base, n) for n in free])
    data = {"twitch": twitch[1], "tetanus": tetanus[1]}
    k = len(free)
    ndim = k + 2
    nwalkers = walkers or max(4 * ndim, 16)
    if nwalkers < 2 * ndim:
        raise ParameterError(f"'walkers' must be at least {2 * ndim} (twice the {ndim} sampled parameters)")

    def log_prob(theta):
        lp = _log_prior(theta, log_base)
        ok = np.isfinite(lp)
        out = np.full(theta.shape[0], -np.inf)
        if not ok.any():
            return out
        pred = predictor(np.exp(theta[ok, :k]))
        ll = np.zeros(int(ok.sum()))
        for j, name in enumerate(("twitch", "tetanus")):
            sigma = np.exp(theta[ok, k + j])
            r = pred[name] - data[name][None, :]
            n = r.shape[1]
            ll += -0.5 * np.sum(r**2, axis=1) / sigma**2 - n * np.log(sigma) - 0.5 * n * math.log(2 * math.pi)
        out[ok] = np.where(np.isfinite(ll), lp[ok] + ll, -np.inf)
        return out

    rng = np.random.default_rng(seed)
    centre = np.concatenate([np.log([start[n] for n in free]), np.log(sig0)])
    centre = np.clip(centre, [math.log(LOW)] * k + [math.log(SIGMA_LOW)] * 2,
                     [math.log(HIGH)] * k + [math.log(SIGMA_HIGH)] * 2)
    p0 = centre + 1e-3 * rng.standard_normal((nwalkers, ndim))
    sampler = emcee.EnsembleSampler(nwalkers, ndim, log_prob, vectorize=True)
    sampler.random_state = np.random.RandomState(int(rng.integers(2**31))).get_state()  # reproducible moves
    names = free + ["sigma_twitch", "sigma_tetanus"]
    state = p0
    tau = np.full(ndim, np.inf)
    converged = False
    while sampler.iteration < max_steps:
        state = sampler.run_mcmc(state, min(check_every, max_steps - sampler.iteration), progress=False)
        tau = sampler.get_autocorr_time(tol=0)
        if np.all(np.isfinite(tau)) and sampler.iteration >= 50 * tau.max():
            converged = True
            break
    burn = int(math.ceil(3 * np.nanmax(tau))) if np.all(np.isfinite(tau)) else sampler.iteration // 2
    burn = min(burn, sampler.iteration // 2)
    chain = sampler.get_chain(discard=burn, flat=True)
    samples = np.exp(chain)
    n_kept = (sampler.iteration - burn) * nwalkers
    ess = {n: float(n_kept / tau[j]) for j, n in enumerate(names)}
    message = (f"converged: chain {sampler.iteration} steps >= 50 autocorrelation times (max {tau.max():.1f})"
               if converged else f"NOT converged: {sampler.iteration} steps < 50 x autocorrelation time "
                                 f"{np.nanmax(tau):.1f}; sample longer (more steps)")
    return Posterior(names, samples, {n: float(samples[:, j].mean()) for j, n in enumerate(names)},
                     {n: float(samples[:, j].std(ddof=1)) for j, n in enumerate(names)},
                     {n: tuple(float(q) for q in np.percentile(samples[:, j], [2.5, 97.5])) for j, n in enumerate(names)},
                     ess, {n: float(tau[j]) for j, n in enumerate(names)}, int(sampler.iteration), nwalkers,
                     float(np.mean(sampler.acceptance_fraction)), converged, message, dict(start))


def corner_plot(post, path):
    """Corner plot of the posterior samples (time constants in ms) written atomically to ``path`` (PNG)."""
    import corner
    from matplotlib.figure import Figure

    from .sweep import _atomic_write

    scale = np.array([1e3 if n.startswith("tau") else 1.0 for n in post.names])
    labels = [f"{n} (ms)" if n.startswith("tau") else n for n in post.names]
    fig = Figure(figsize=(2.0 * len(post.names), 2.0 * len(post.names)))
    corner.corner(post.samples * scale, labels=labels, quantiles=[0.025, 0.5, 0.975], show_titles=True,
                  title_fmt=".3g", fig=fig)
    _atomic_write(lambda tmp: fig.savefig(tmp, format="png", dpi=90), path)
