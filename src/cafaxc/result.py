"""Simulation result: time, states by name, forces in newtons, constraint residual, solver statistics."""
from __future__ import annotations

import csv
from dataclasses import dataclass, field

import numpy as np

from .settings import DEFAULT_SETTINGS


def fibre_cosine(params, l_ce):
    """cos α of the constant-thickness pennation stage at fibre lengths ``l_ce`` (m); ones without pennation."""
    from .equations.pennation import pennation_cosine

    h = getattr(params, "pennation_height", 0.0)
    l_ce = np.asarray(l_ce, float)
    if not h:
        return np.ones_like(l_ce)
    return np.array([pennation_cosine(float(v), h) for v in l_ce.ravel()]).reshape(l_ce.shape)


def _residual(f_se, f_pe, f_ce, params, l_ce):
    if l_ce is None or not getattr(params, "pennation_height", 0.0):
        return f_se - f_pe - f_ce
    c = fibre_cosine(params, l_ce)
    return f_se - f_pe * c - f_ce * c


@dataclass
class Result:
    """One simulated run: time, excitation, every state by name, the forces in newtons and how the solver did.

    ``result["Q1"]`` (any state or column name) returns that array; `to_dataframe` and `to_csv`
    give the whole table.

    Attributes
    ----------
    model : str
        Name of the model that was run (``"cafaxc"``, ``"hill"``, ...).
    t : numpy.ndarray
        Output times, s, shape (n_t,).
    u : numpy.ndarray
        Excitation at the output times, dimensionless (before the floor u_min of docs/model.md §3.1).
    states : dict of str to numpy.ndarray
        Every state of the model by name, each of shape (n_t,), e.g. ``c``, ``r``, ``Q0``–``Q2``, ``l_ce``.
    units : dict of str to str
        Unit of each state (``"m"`` for lengths, ``""`` for dimensionless states, ``"rad"``, ``"rad/s"``).
    F_se, F_pe, F_ce : numpy.ndarray
        Series elastic (tendon), parallel elastic and contractile-element force, N, shape (n_t,). ``F_se`` is the
        force the muscle applies to the skeleton.
    l_mt : numpy.ndarray
        Muscle–tendon-unit length, m, shape (n_t,).
    stats : dict
        Solver statistics: ``steps``, ``rejected``, ``rhs_evaluations``, ``engine``.
    params : MuscleParameters
        The parameter set that was simulated.
    options : ModelOptions or None
        The model options that were used.
    extra : dict
        Engine-specific extras, e.g. the final strain distribution of the Huxley model.
    settings : NumericalSettings
        The numerical settings that were used (excitation floor, Huxley strain grid).
    """

    model: str
    t: np.ndarray
    u: np.ndarray
    states: dict  # name -> array
    units: dict  # name -> unit
    F_se: np.ndarray
    F_pe: np.ndarray
    F_ce: np.ndarray
    l_mt: np.ndarray
    stats: dict
    params: object
    options: object = None
    extra: dict = field(default_factory=dict)  # e.g. the final Huxley distribution
    settings: object = DEFAULT_SETTINGS

    @property
    def residual(self) -> np.ndarray:
        """Force-equilibrium residual F_T − (F_P + F_CE) cos α in N (docs/model.md §16 B5; cos α = 1 without pennation)."""
        return _residual(self.F_se, self.F_pe, self.F_ce, self.params, self.states.get("l_ce"))

    def __getitem__(self, name):
        if name in self.states:
            return self.states[name]
        if name in self.columns():
            return getattr(self, name)
        raise KeyError(f"no output {name!r}; available: {', '.join(self.columns())}")

    def columns(self):
        """Column names of `table`: ``t``, ``u``, the states, ``F_se``, ``F_pe``, ``F_ce``, then any extra columns
        (e.g. the energy rates ``cafaxc simulate --energetics`` adds)."""
        return ["t", "u", *self.states, "F_se", "F_pe", "F_ce", *self.extra.get("columns", {})]

    def table(self) -> np.ndarray:
        """All outputs as one (n_t, n_columns) array in the order of `columns` (SI units)."""
        cols = [self.t, self.u, *self.states.values(), self.F_se, self.F_pe, self.F_ce,
                *self.extra.get("columns", {}).values()]
        return np.column_stack(cols)

    def to_csv(self, path, overwrite: bool = False):
        """Write a CSV with a header row (columns as `columns`), atomically; refuses to replace a file unless
        ``overwrite``."""
        from .files import atomic_open, check_output_file

        path = check_output_file(path, overwrite)
        with atomic_open(path, "w", newline="") as fh:
            self.write_csv(fh)
        return path

    def write_csv(self, stream):
        """Write the CSV text (header row, then one row per time) to an open text stream."""
        writer = csv.writer(stream)
        writer.writerow(self.columns())
        for row in self.table():
            writer.writerow([repr(float(v)) for v in row])

    def to_dataframe(self):
        """A pandas DataFrame of `table` (requires pandas)."""
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("Result.to_dataframe needs pandas: pip install pandas") from None
        return pd.DataFrame(self.table(), columns=self.columns())

    def energetics(self, method="mechanistic", parameters=None):
        """Energy-rate series (W), their integrals (J) and breakdown: `cafaxc.energetics.energy_rates`.

        method: "mechanistic" (calcium transport + cross-bridge ATP; dm, cafaxc, huxley), "umberger2003",
        "bhargava2004" or "lichtwark2005"; parameters: `cafaxc.energetics.EnergeticsParameters` (default: documented values).
        """
        from .energetics import energy_rates

        return energy_rates(self, method, parameters)


@dataclass
class BatchResult:
    """Many runs of one model on one time grid (`simulate_batch`): the fields of `Result`
    with arrays indexed [member, time].

    ``batch["F_se"]`` (or any state or column name) is an (m, n_t) array; ``batch[i]`` is member ``i`` as a
    `Result`; ``params`` lists each member's parameter set and ``stats`` holds per-member arrays.
    """

    model: str
    t: np.ndarray  # (n_t,) s
    u: np.ndarray  # (n_t,) excitation, shared by every member
    states: dict  # name -> (m, n_t)
    units: dict  # name -> unit
    F_se: np.ndarray  # (m, n_t) N
    F_pe: np.ndarray  # (m, n_t) N
    F_ce: np.ndarray  # (m, n_t) N
    l_mt: np.ndarray  # (m, n_t) m
    stats: dict  # name -> (m,) array
    params: list  # one parameter set per member
    options: object = None
    settings: list = None  # one NumericalSettings per member (None: the defaults)
    # the contiguous tables the arrays above are views of: states (m, n_t, n_x), forces (m, n_t, 3) and l_mt, which a
    # later `simulate_batch(..., out=this)` overwrites instead of allocating its own
    tables: tuple = field(default=None, repr=False, compare=False)

    def __getstate__(self):
        """Pickled without `tables` (the arrays the fields are views of, which would be written twice): an unpickled
        batch is not an ``out=`` target."""
        return {**self.__dict__, "tables": None}

    def __len__(self):
        return self.F_se.shape[0]

    @property
    def residual(self) -> np.ndarray:
        """Force-equilibrium residual F_T − (F_P + F_CE) cos α in N, (m, n_t) (docs/model.md §16 B5)."""
        l_ce = self.states.get("l_ce")
        return np.array([_residual(self.F_se[i], self.F_pe[i], self.F_ce[i], self.params[i],
                                   None if l_ce is None else l_ce[i]) for i in range(len(self))]).reshape(
            self.F_se.shape)

    def columns(self):
        return ["t", "u", *self.states, "F_se", "F_pe", "F_ce"]

    def __getitem__(self, key):
        if isinstance(key, str):
            if key in self.states:
                return self.states[key]
            if key in self.columns():
                return getattr(self, key)
            raise KeyError(f"no output {key!r}; available: {', '.join(self.columns())}")
        if isinstance(key, (bool, np.bool_)) or not isinstance(key, (int, np.integer)):
            raise TypeError(f"a batch is indexed by a member number or an output name, got {key!r}")
        m = len(self)
        if not -m <= key < m:
            raise IndexError(f"batch member {key} out of range for a batch of {m}")
        i = int(key) % m
        return Result(self.model, self.t.copy(), self.u.copy(), {n: v[i].copy() for n, v in self.states.items()},
                      dict(self.units), self.F_se[i].copy(), self.F_pe[i].copy(), self.F_ce[i].copy(),
                      self.l_mt[i].copy(), {k: (v[i].item() if isinstance(v, np.ndarray) else v)
                                           for k, v in self.stats.items()}, self.params[i], self.options,
                      settings=DEFAULT_SETTINGS if self.settings is None else self.settings[i])

    def __iter__(self):
        return (self[i] for i in range(len(self)))

    def to_dataframe(self):
        """A long-format pandas DataFrame: a ``member`` column, then the columns of `Result.to_dataframe`."""
        try:
            import pandas as pd
        except ImportError:
            raise ImportError("BatchResult.to_dataframe needs pandas: pip install pandas") from None
        m, n_t = self.F_se.shape
        data = {"member": np.repeat(np.arange(m), n_t), "t": np.tile(self.t, m), "u": np.tile(self.u, m)}
        for name, values in self.states.items():
            data[name] = values.reshape(-1)
        for name in ("F_se", "F_pe", "F_ce"):
            data[name] = getattr(self, name).reshape(-1)
        return pd.DataFrame(data)
