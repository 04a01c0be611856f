"""railvib from Python: ride dynamics and running stability of railway vehicles.

Load a compiled vehicle (``"rigid"``, ``"flexible"``, every name ``railvib.models()`` lists)
or a vehicle file (``.rv``, loaded at run time), then analyse it: matrices, modes, RMS (exact
by residues on rational track spectra, adaptive quadrature otherwise), PSD, speed sweeps on
all cores, ride comfort (EN 12299, ISO 2631) and a time-domain run. Units are SI except the
speeds, in km/h as on the command line. Results equal the ``railvib`` command's JSON bit for
bit: both parse their arguments with the same parsers and call the same runtime.

>>> import railvib
>>> m = railvib.load("flexible")
>>> round(m.rms(200.0)["centre"], 4)
0.1247
"""

from __future__ import annotations as _annotations

import json as _json
import numbers as _numbers
import os as _os
from typing import Dict as _Dict
from typing import List as _List
from typing import Mapping as _Mapping
from typing import Optional as _Optional
from typing import Sequence as _Sequence
from typing import Union as _Union

import numpy as _np

from . import _figure, _native
from ._native import AnalysisError, ModelError

__all__ = [
    "load",
    "models",
    "explain",
    "profile_spectrum",
    "Model",
    "ModelError",
    "AnalysisError",
    "DEFAULT_TRACK",
    "__version__",
]

#: The package's version, the command line's (``railvib --version``).
__version__: str = _native.version()

#: The track of every analysis unless one is given: ORE B176 high disturbance, A = 1.080e-6 m rad.
DEFAULT_TRACK = "ore-b176-high"

_Set = _Optional[_Mapping[str, float]]

#: ``track_file``: a table's path (the vertical level), or ``{channel: path}`` with the
#: channels ``vertical`` (required), ``cross-level`` and ``alignment``.
_TrackFile = _Optional[_Union[str, "_os.PathLike[str]", _Mapping[str, _Union[str, "_os.PathLike[str]"]]]]


def _set(values: _Set) -> _List[tuple]:
    """The overrides as (name, value) pairs, in the order given."""
    if values is None:
        return []
    if not isinstance(values, _Mapping):
        raise ValueError("set: a dict of parameter name to value (SI units)")
    return [(str(k), float(v)) for k, v in values.items()]


def _track(track: str, track_file: _TrackFile) -> "_native.NativeTrack":
    """The track: the spectrum named ``track``, or the tables of ``track_file`` (as
    ``--track-file [CHANNEL=]FILE``: each file read and checked, the vertical level's
    required), not both."""
    if track_file is None:
        return _native.track(str(track), None)
    if track != DEFAULT_TRACK:
        raise ValueError(f"track `{track}` and track_file: give one, a spectrum by name or tables")
    if isinstance(track_file, _Mapping):
        if not track_file:
            raise ValueError("track_file: an empty dict; give {\"vertical\": FILE} at least")
        files = [(str(c), _os.fspath(p)) for c, p in track_file.items()]
    elif isinstance(track_file, (str, _os.PathLike)):
        files = [(None, _os.fspath(track_file))]
    else:
        raise TypeError(
            f"track_file: a path or a dict of channel to path, not {type(track_file).__name__}"
        )
    return _native.track(DEFAULT_TRACK, files)


def _number(value, name: str) -> float:
    """``value`` as a float; a string, a bool or another non-number is a ``TypeError``."""
    if isinstance(value, bool) or not isinstance(value, _numbers.Real):
        raise TypeError(f"{name}: a number, not {type(value).__name__} {value!r}")
    return float(value)


def _columns(axis: str, values: _Sequence[float], names: _Sequence[str], rows) -> _Dict[str, _np.ndarray]:
    """``{axis: values, name: row, ..}`` as 1-D float arrays."""
    out = {axis: _np.array(values, dtype=_np.float64)}
    for name, row in zip(names, rows):
        out[name] = _np.array(row, dtype=_np.float64)
    return out


def models() -> _List[str]:
    """The names of the compiled vehicles (``railvib models``)."""
    return list(_native.models())


def explain(code: _Optional[str] = None) -> str:
    """What an error or warning code of the vehicle DSL means, with an erroneous example and
    its correction: the text ``railvib explain CODE`` prints (``"E0015"``, ``"W0001"``;
    leading zeros, and an error's ``E``, may be left out). Without a code, every code with its
    title, one a line. A code that is none raises ``ValueError`` with the command's message.
    """
    if code is not None and not isinstance(code, str):
        raise TypeError(f"code: a str such as \"E0015\", not {type(code).__name__} {code!r}")
    return _native.explain(code)


def profile_spectrum(
    path: _Union[str, "_os.PathLike[str]"], channel: str = "vertical", segment_m: float = 204.8
) -> dict:
    """Welch's estimate of one channel of the measured profile in ``path``, as ``railvib psd
    --from-profile`` makes it: the profile resampled at its mean spacing, Hann segments of
    about ``segment_m`` metres (a power of two of samples), half overlap.

    A dict: ``wavenumber_per_m`` and ``psd`` (one-sided per cycle/m: m^2/(1/m), rad^2/(1/m)
    for the ``cross-level``), 1-D float arrays, and ``table``, the text a ``track_file``
    reads (the command's output).
    """
    if not isinstance(channel, str):
        raise TypeError(f"channel: a str such as \"vertical\", not {type(channel).__name__}")
    n, psd, table = _native.profile_spectrum(_os.fspath(path), channel, _number(segment_m, "segment_m"))
    return {"wavenumber_per_m": _np.asarray(n, dtype=float), "psd": _np.asarray(psd, dtype=float), "table": table}


def load(name_or_path: _Union[str, "_os.PathLike[str]"]) -> "Model":
    """A vehicle: a compiled model by name, or the path of a vehicle file (``.rv``).

    A file with errors raises :class:`ModelError` (a ``ValueError``) whose message is the
    rendered diagnostics (``error[E0015]``, file:line:column, the text with a caret, help)
    and whose ``diagnostics`` are the same as dicts (as ``railvib check --format json``
    gives them; ``railvib explain CODE`` explains a code); an unknown name raises
    ``ValueError`` listing the compiled models.
    """
    return Model(_native.load(_os.fspath(name_or_path)))


class Model:
    """A vehicle model: its coordinates, inputs, outputs, parameters, and its analyses.

    Every analysis takes ``set``, a dict of primary parameter values (SI units) overriding
    the defaults; derived parameters follow. An unknown or derived name, or a speed outside
    the allowed range, raises ``ValueError`` with the command line's message (values named as
    this API's arguments); a model that cannot be analysed raises :class:`AnalysisError`.
    Every analysis on a random track takes ``track`` (a spectrum by name) or, instead,
    ``track_file``: tabulated spectra as ``--track-file [CHANNEL=]FILE`` reads them, a path
    (the vertical level) or ``{"vertical": path, "cross-level": path, "alignment": path}``
    (the vertical level required, the others where the vehicle sees them); a table clipped
    to the wavelengths 0.1-1000 m is said by a ``UserWarning``.
    """

    __slots__ = ("_m",)

    def __init__(self, native: "_native.NativeModel") -> None:
        self._m = native

    def __repr__(self) -> str:
        return f"railvib.Model({self.name!r}: {len(self.dofs)} coordinates, outputs {self.outputs})"

    @property
    def name(self) -> str:
        """The vehicle's name, as in its file."""
        return self._m.name

    @property
    def dofs(self) -> _List[str]:
        """The generalised coordinates, in matrix order."""
        return list(self._m.dofs)

    @property
    def inputs(self) -> _List[str]:
        """The columns of the input matrices, front first: each wheelset's vertical level
        (its name) and, where the vehicle sees them, its cross-level angle
        (``name/cross-level``) and alignment (``name/alignment``)."""
        return list(self._m.inputs)

    @property
    def channels(self) -> _List[str]:
        """The track channel of each input column: ``vertical``, ``cross-level`` or
        ``alignment``."""
        return list(self._m.channels)

    @property
    def outputs(self) -> _List[str]:
        """The output points (acceleration in their direction, m/s^2)."""
        return list(self._m.outputs)

    @property
    def directions(self) -> _List[str]:
        """The direction of each output: ``vertical``, ``lateral`` or ``longitudinal``."""
        return list(self._m.directions)

    @property
    def warnings(self) -> _List[dict]:
        """A vehicle file's warnings (``W0001``: an unused parameter, ..), as dicts like those
        of ``railvib check --format json`` (``code``, ``message``, ``severity``, ``primary``,
        ``help``, ..); empty for a compiled model. Loading prints nothing."""
        return _json.loads(self._m.warnings_json)

    @property
    def params(self) -> _Dict[str, float]:
        """Every parameter, primary and derived, with its value at the defaults (SI units)."""
        return {name: value for name, value, _unit, _derived in self._m.params}

    def matrices(self, set: _Set = None) -> _Dict[str, _np.ndarray]:
        """The system matrices at ``set`` as 2-D float arrays.

        ``M``, ``C``, ``K`` (coordinates x coordinates), ``Ku``, ``Cu`` (and ``Mu`` where an
        inerter reaches the track; coordinates x inputs) and ``O`` (outputs x coordinates):
        ``M q'' + C q' + K q = Ku u + Cu u' (+ Mu u'')``, ``y = O q``.
        """
        out = {}
        for name, (rows, cols, values) in self._m.matrices(_set(set)):
            out[name] = _np.array(values, dtype=_np.float64).reshape(rows, cols)
        return out

    def modes(self, set: _Set = None) -> _List[dict]:
        """The modes at ``set``, lowest first.

        Each a dict: ``frequency_hz`` (undamped), ``damped_hz``, ``damping_ratio``,
        ``dominant`` (the coordinate with the largest share of the mode's energy),
        ``multiplicity`` and ``defective`` (for a repeated eigenvalue), ``shape`` (complex
        array over the coordinates).
        """
        out = []
        for f, fd, zeta, dominant, mult, defective, shape in self._m.modes(_set(set)):
            out.append(
                {
                    "frequency_hz": f,
                    "damped_hz": fd,
                    "damping_ratio": zeta,
                    "dominant": dominant,
                    "multiplicity": mult,
                    "defective": defective,
                    "shape": _np.array([complex(re, im) for re, im in shape], dtype=_np.complex128),
                }
            )
        return out

    def rms(
        self,
        speed_kmh: float,
        set: _Set = None,
        track: str = DEFAULT_TRACK,
        weighting: _Optional[str] = None,
        method: str = "auto",
        allow_unconverged: bool = False,
        track_file: _TrackFile = None,
    ) -> _Dict[str, float]:
        """RMS acceleration (m/s^2) in each output's direction at ``speed_kmh`` (km/h).

        ``track``: ``ore-b176-high`` (default), ``ore-b176-low``, ``fra-1`` .. ``fra-6``,
        ``china-hsr``, ``A=VALUE`` (ORE B176 form, m rad) or ``white-acceleration:A=VALUE``.
        ``weighting``: ``None`` (plain), ``wb-en12299``, ``wb-iso8041``, ``wk`` or ``wd``.
        ``method``: ``auto`` (exact by residues where the spectrum is rational, else adaptive
        quadrature to 1e-6), ``exact`` (an error where it does not apply) or ``quadrature``.
        A quadrature that misses its tolerance raises ``AnalysisError`` unless
        ``allow_unconverged``; an undamped mode the track excites makes every RMS unbounded,
        an ``AnalysisError`` naming it. Equal bit for bit to ``railvib rms --format json``.
        """
        values = self._m.rms(
            _number(speed_kmh, "speed_kmh"), _set(set), _track(track, track_file), weighting, method,
            bool(allow_unconverged),
        )
        return dict(zip(self.outputs, values))

    def psd(
        self,
        speed_kmh: float,
        fmax: float = 20.0,
        df: float = 0.01,
        set: _Set = None,
        track: str = DEFAULT_TRACK,
        weighting: _Optional[str] = None,
        track_file: _TrackFile = None,
    ) -> _Dict[str, _np.ndarray]:
        """The acceleration PSD at every output at ``speed_kmh`` (km/h), one-sided per Hz ((m/s^2)^2/Hz);
        with ``weighting`` (as ``rms``'s) that of the weighted acceleration.

        A dict of 1-D float arrays: ``frequency_hz`` (``0, df, .., fmax``) and each output,
        as ``railvib psd`` writes them; its integral over frequency is the variance.
        """
        freqs, values = self._m.psd(_number(speed_kmh, "speed_kmh"), _number(fmax, "fmax"), _number(df, "df"), _set(set),
            _track(track, track_file), weighting,
        )
        return _columns("frequency_hz", freqs, self.outputs, values)

    def frf(
        self,
        speed_kmh: _Optional[float] = None,
        fmax: float = 20.0,
        df: float = 0.01,
        set: _Set = None,
        quantity: str = "displacement",
    ) -> dict:
        """The frequency responses of every output on ``0, df, .., fmax`` Hz, as ``railvib frf
        --format json``: per input and, at ``speed_kmh`` (km/h), to the whole track of each
        channel (every wheel's input delayed).

        ``quantity``: ``"displacement"`` (the output's displacement per unit input, a
        transmissibility: m/m, m/rad for the cross-level) or ``"acceleration"`` ((m/s^2) per
        unit input). A dict: ``model``, ``speed_kmh`` (``None`` without one), ``quantity``,
        ``frequency_hz`` (1-D float array) and ``outputs``: ``{OUTPUT: {OF: {"unit",
        "magnitude", "phase_deg"}}}`` with ``OF`` each input (``m.inputs``) and, at a speed,
        ``track`` (the vertical level) and ``track:cross-level``, ``track:alignment``; the
        magnitudes and phases (degrees, -180 to 180) 1-D float arrays.
        """
        speed = None if speed_kmh is None else _number(speed_kmh, "speed_kmh")
        if not isinstance(quantity, str):
            raise TypeError(f"quantity: \"displacement\" or \"acceleration\", not {quantity!r}")
        freqs, responses = self._m.frf(
            speed, _number(fmax, "fmax"), _number(df, "df"), _set(set), quantity
        )
        outputs: _Dict[str, dict] = {}
        for output, of, unit, magnitude, phase in responses:
            outputs.setdefault(output, {})[of] = {
                "unit": unit,
                "magnitude": _np.array(magnitude, dtype=_np.float64),
                "phase_deg": _np.array(phase, dtype=_np.float64),
            }
        return {
            "model": self.name,
            "speed_kmh": speed,
            "quantity": quantity,
            "frequency_hz": _np.array(freqs, dtype=_np.float64),
            "outputs": outputs,
        }

    def sweep(
        self,
        speeds_kmh: _Sequence[float],
        set: _Set = None,
        track: str = DEFAULT_TRACK,
        method: str = "auto",
        weighting: _Optional[str] = None,
        track_file: _TrackFile = None,
    ) -> _Dict[str, _np.ndarray]:
        """RMS at every output over the speeds (km/h), on all cores; with ``weighting`` (as
        ``rms``'s) the weighted RMS.

        A dict of 1-D float arrays: ``speed_kmh`` and each output (m/s^2). The GIL is released
        while it runs, so other Python threads go on.
        """
        if isinstance(speeds_kmh, (str, bytes)):
            raise TypeError(f"speeds_kmh: numbers, not str {speeds_kmh!r}")
        speeds = [_number(v, "speeds_kmh") for v in _np.asarray(speeds_kmh, dtype=object).ravel()]
        values = self._m.sweep(speeds, _set(set), _track(track, track_file), method, weighting)
        return _columns("speed_kmh", speeds, self.outputs, values)

    def comfort(
        self,
        speed_kmh: float,
        weighting: str = "wb-en12299",
        set: _Set = None,
        track: str = DEFAULT_TRACK,
        points: int = 53,
        percentile: str = "exact",
        track_file: _TrackFile = None,
    ) -> dict:
        """Ride comfort at every output and along the carbody at ``speed_kmh`` (km/h), as ``railvib comfort --format json``.

        ``{"model", "speed_kmh", "weighting", "method", "track", "points": {OUTPUT: {"rms",
        "weighted_rms", "n_mv", "wz", "a_p95", "a_p50", "percentile", "bandwidth_hz"}},
        "worst": {"body", "position_m", "weighted_rms", "rms", "n_mv", "wz", "percentile"}}``:
        N_MV,z = 6 a_P95 (EN 12299), Sperling's Wz, the worst point along the first output's
        body from ``points`` evenly spaced points, refined (position from the body's centre,
        positive to the front). ``percentile``: ``"exact"`` (the law of the 5-s mean square,
        to 1e-6; ``a_p50`` too) or ``"bandwidth"`` (the fast approximation, ``a_p50`` None);
        the profile along the body always uses the fast one. ``"floor"``: EN 12299's mean
        comfort at each floor point (the outputs grouped by body and position), ``{POINT:
        {"body", "position_m", "n_mv", "class", "a_xp95", "a_yp95", "a_zp95", "a_xp50",
        "a_yp50", "a_zp50", "outputs": {"x", "y", "z"}, "missing", "percentile"}}`` with
        ``N_MV = 6 sqrt(a_xp95^2 + a_yp95^2 + a_zp95^2)`` (Wd on x and y, Wb on z; a direction
        not observed is zero and listed in ``missing``), ``"floor_worst"`` the worst point of
        each body, ``"floor_weightings"`` and ``"floor_profile"`` (N_MV along the body in three
        directions, by the bandwidth: ``"positions_m"``, ``"n_mv"``, ``"a_xp95"``, ..., ``"worst"``).
        """
        text = self._m.comfort(
            _number(speed_kmh, "speed_kmh"), weighting, _set(set), _track(track, track_file), int(points),
            str(percentile),
        )
        return _json.loads(text)

    def comfort_map(
        self,
        speeds_kmh: _Sequence[float],
        weighting: str = "wb-en12299",
        set: _Set = None,
        track: str = DEFAULT_TRACK,
        body: _Optional[str] = None,
        points: int = 53,
        percentile: str = "exact",
        track_file: _TrackFile = None,
    ) -> dict:
        """A comfort map over ``speeds_kmh`` (km/h), as ``railvib comfort --speed A:B:STEP --format json``.

        ``{"speeds_kmh", "body", "positions_m", "rows": [{"speed_kmh", "floor": {POINT: {"n_mv",
        "class", "a_xp95", "a_yp95", "a_zp95", ..}}, "n_mv_along", "worst"}], ..}``: EN 12299's
        N_MV at the floor points (percentiles by ``percentile``) and along ``body`` (the first
        output's by default; the bandwidth's percentiles) at each speed.
        """
        text = self._m.comfort_map(
            [float(v) for v in speeds_kmh], weighting, _set(set), _track(track, track_file),
            None if body is None else str(body), int(points), str(percentile),
        )
        return _json.loads(text)

    def comfort_complete(
        self,
        speed_kmh: float,
        weighting: str = "wb-en12299",
        set: _Set = None,
        track: str = DEFAULT_TRACK,
        percentile: str = "exact",
        floor: str = "seat_floor",
        seat_pan: str = "seat_pan",
        seat_back: str = "seat_back",
        track_file: _TrackFile = None,
    ) -> dict:
        """EN 12299's complete method at ``speed_kmh`` (km/h), as ``railvib comfort --method complete --format json``.

        ``{"n_va", "class_va", "n_vd", "class_vd", "percentile", "floor": {"point", "a_xp95",
        "a_yp95", "a_zp95", "a_xp50", "a_yp50", "a_zp50"}, "seat_pan": {"point", "a_ya95",
        "a_za95", ..}, "seat_back": {"point", "a_xd95", "a_xd50"}, ..}``: seated
        ``N_VA = 4 a_ZP95 + 2 sqrt(a_YA95^2 + a_ZA95^2) + 4 a_XD95`` and standing
        ``N_VD = 3 sqrt(16 a_XP50^2 + 4 a_YP50^2 + a_ZP50^2) + 5 a_YP95`` from the floor point
        ``floor`` (P), the seat pan ``seat_pan`` (A) and the seat back ``seat_back`` (D), floor
        points as ``comfort``'s ``"floor"`` names them (the defaults are ``seated3d.rv``'s).
        """
        text = self._m.comfort_complete(
            _number(speed_kmh, "speed_kmh"), weighting, _set(set), _track(track, track_file), str(percentile),
            str(floor), str(seat_pan), str(seat_back),
        )
        return _json.loads(text)

    def plot(
        self,
        kind: str,
        out: _Union[str, "_os.PathLike[str]", None] = None,
        *,
        speed_kmh: _Optional[float] = None,
        speeds_kmh: _Optional[_Sequence[float]] = None,
        fmax: float = 20.0,
        df: float = 0.01,
        set: _Set = None,
        track: str = DEFAULT_TRACK,
        track_file: _TrackFile = None,
        weighting: _Optional[str] = None,
        count: int = 6,
        along: _Optional[str] = None,
    ):
        """The figure ``kind`` of ``railvib plot KIND``: ``"frf"`` (frequency responses;
        ``speed_kmh`` adds the whole track's), ``"psd"`` (acceleration PSDs at ``speed_kmh``,
        ``weighting``-weighted when given), ``"rms-speed"`` (RMS against ``speeds_kmh``),
        ``"modes"`` (the ``count`` lowest mode shapes, at most 12) or ``"comfort"`` (EN 12299's
        N_MV along ``along``, the first output's body by default, at ``speed_kmh``; ``weighting``
        Wb's variant on z), on ``0, df, .., fmax`` Hz for frf and psd.

        With ``out`` (``.svg``, or ``.png``: 16 cm at 300 dpi) the figure is written there,
        atomically, the same file as ``railvib plot KIND --out`` writes, and ``None``
        returned. Without it, a ``matplotlib.figure.Figure`` drawn from the same data (the
        same panels, curves, labels, log axes and bands; matplotlib's look); ``ImportError``
        when matplotlib is not installed (``pip install matplotlib``).
        """
        if not isinstance(kind, str):
            raise TypeError(f"kind: frf, psd, rms-speed, modes or comfort, not {kind!r}")
        speed = None if speed_kmh is None else _number(speed_kmh, "speed_kmh")
        if isinstance(speeds_kmh, (str, bytes)):
            raise TypeError(f"speeds_kmh: numbers, not str {speeds_kmh!r}")
        speeds = None if speeds_kmh is None else [
            _number(v, "speeds_kmh") for v in _np.asarray(speeds_kmh, dtype=object).ravel()
        ]
        if kind == "rms-speed" and speed is not None:
            raise ValueError("plot rms-speed: give speeds_kmh, the speeds of its curves, not speed_kmh")
        if kind != "rms-speed" and speeds is not None:
            raise ValueError(f"plot {kind}: speeds_kmh goes with rms-speed; give speed_kmh, one speed")
        if isinstance(count, bool) or not isinstance(count, _numbers.Integral) or count < 0:
            raise ValueError(f"count {count!r}: a non-negative integer")
        native_track = _track(track, track_file)
        if out is None:
            try:
                from matplotlib.figure import Figure
            except ImportError as e:
                raise ImportError(
                    "Model.plot without out draws with matplotlib, which is not installed: "
                    "pip install matplotlib, or give out=\"figure.svg\""
                ) from e
        data = self._m.plot(
            kind, None if out is None else _os.fspath(out), speed, speeds, _number(fmax, "fmax"),
            _number(df, "df"), _set(set), native_track, weighting, int(count), along,
        )
        if out is not None:
            return None
        return _figure.matplotlib_figure(Figure, *data)

    def simulate(
        self,
        speed_kmh: float,
        length_m: _Optional[float] = None,
        seed: int = 1,
        set: _Set = None,
        track: str = DEFAULT_TRACK,
        track_file: _TrackFile = None,
        track_profile: _Optional[_Union[str, "_os.PathLike[str]"]] = None,
    ) -> _Dict[str, _np.ndarray]:
        """A time-domain run at ``speed_kmh`` (km/h) over ``length_m`` metres of a seeded random
        track, or of the measured profile in the file ``track_profile``.

        Newmark integration with dt = 1 ms. On a random track the record starts after a 20 s
        run-in; on a measured profile the vehicle starts on level track at its first row and
        every step is recorded (all of the profile when ``length_m`` is None; the file's format
        is ``railvib simulate --track-profile``'s).

        A dict of 1-D float arrays: ``time_s``, each output's acceleration (m/s^2) and
        ``track:INPUT``, the track under each input column (m, rad for a cross-level); the same
        histories as ``railvib simulate --seed SEED --sample-rate 1000 --out`` (or
        ``--track-profile FILE``).
        """
        if isinstance(seed, bool) or int(seed) != seed or seed < 0:
            raise ValueError(f"seed {seed}: a non-negative integer")
        length = None if length_m is None else _number(length_m, "length_m")
        if track_profile is not None:
            if seed != 1 or track != DEFAULT_TRACK or track_file is not None:
                raise ValueError("track_profile is the track: no seed, track or track_file beside it")
            time, outputs, inputs = self._m.simulate_profile(
                _number(speed_kmh, "speed_kmh"), _os.fspath(track_profile), length, _set(set)
            )
        else:
            if length is None:
                raise TypeError("simulate() needs length_m on a random track")
            time, outputs, inputs = self._m.simulate(
                _number(speed_kmh, "speed_kmh"), length, int(seed), _set(set), _track(track, track_file),
            )
        out = _columns("time_s", time, self.outputs, outputs)
        out.update(_columns("time_s", time, [f"track:{n}" for n in self.inputs], inputs))
        return out

    def stability(self, speeds_kmh: _Sequence[float], set: _Set = None) -> _List[dict]:
        """Running stability at each of ``speeds_kmh`` (km/h), as ``railvib stability``: a
        model on wheelsets (another raises ``ValueError``).

        Each a dict: ``speed_kmh``, ``min_damping_ratio`` and the least damped mode's
        ``frequency_hz`` and ``dominant`` coordinate, ``eigenvalues`` (complex array, rad/s,
        upper half plane). An unstable system is an answer (a negative damping ratio).
        """
        rows = self._m.stability([float(v) for v in speeds_kmh], _set(set))
        return [
            {
                "speed_kmh": float(v),
                "min_damping_ratio": zeta,
                "frequency_hz": f,
                "dominant": dominant,
                "eigenvalues": _np.array([complex(re, im) for re, im in eig], dtype=_np.complex128),
            }
            for v, (zeta, f, dominant, eig) in zip(speeds_kmh, rows)
        ]

    def critical_speed(
        self,
        speed_range_kmh: _Sequence[float],
        threshold: float = 0.0,
        set: _Set = None,
        gradient: bool = False,
    ) -> dict:
        """The lowest speed in ``speed_range_kmh`` = ``(A, B)`` km/h at which the least damping
        ratio falls to ``threshold`` (0: the linear hunting speed), to 1e-9, as
        ``railvib stability --critical --format json``.

        A dict: ``critical_speed_kmh`` (``None`` when stable over the whole range: then
        ``stable`` is True; or when the range's lower end is already at or below the threshold:
        ``unstable_from_kmh``), ``frequency_hz``, ``damping_ratio``, ``dominant``,
        ``threshold``; with ``gradient``, ``gradient``: ``{param: dV_crit/dparam}`` in km/h per
        SI unit, exact.
        """
        lo, hi = (float(x) for x in speed_range_kmh)
        if not lo < hi:
            raise ValueError(f"speed_range_kmh {speed_range_kmh}: the lower speed below the upper")
        status, v, f, zeta, dominant, grad = self._m.critical_speed(
            lo, hi, float(threshold), _set(set), bool(gradient)
        )
        out = {"threshold": float(threshold), "stable": status == "stable"}
        if status == "crossing":
            out.update(
                critical_speed_kmh=v, frequency_hz=f, damping_ratio=zeta, dominant=dominant
            )
        else:
            out["critical_speed_kmh"] = None
        if status == "unstable_from":
            out["unstable_from_kmh"] = v
        if gradient and status == "crossing":
            out["gradient"] = dict(grad)
        return out

    def optimize(
        self,
        params: _Mapping[str, _Sequence[float]],
        output: _Optional[str] = None,
        speed_kmh: _Union[float, _Sequence[float], None] = None,
        aggregate: str = "max",
        set: _Set = None,
        track: str = DEFAULT_TRACK,
        weighting: _Optional[str] = None,
        objective: str = "rms",
        constraint: _Optional[str] = None,
        threshold: float = 0.0,
        along: _Optional[str] = None,
        track_file: _TrackFile = None,
    ) -> dict:
        """The design parameters in a box that minimise an RMS or N_MV or maximise the critical
        speed, as ``railvib optimize --param NAME=A:B ..``.

        ``params``: ``{name: (low, high)}``. ``objective="rms"``: the RMS at ``output`` (or
        ``"max"``, the largest over the outputs) at ``speed_kmh`` (one speed or several,
        combined by ``aggregate``, ``max`` or ``mean``), plain or ``weighting``-weighted;
        ``objective="critical_speed"``: the critical speed maximised, ``speed_kmh`` the range
        ``(A, B)`` searched; ``objective="n_mv"``: EN 12299's N_MV (exact percentiles) at the
        floor point ``output`` or the worst (``"max"``, of the body ``along`` when given),
        ``weighting`` Wb's variant on z. ``constraint="critical_speed >= KMH"``: a stability margin the
        optimum must meet (the critical speed defined by ``threshold``).

        A dict: ``optimum`` ``{name: value}``, ``objective`` (the RMS, m/s^2, or minus the
        critical speed in m/s), ``evaluations``, ``converged``, and with a margin or the
        critical speed as objective ``critical_speed_kmh`` (``None``: stable over the search)
        and ``margin_met``.
        """
        if not isinstance(params, _Mapping) or not params:
            raise ValueError("params: a dict of parameter name to (low, high)")
        bounds = [(str(n), float(lo), float(hi)) for n, (lo, hi) in params.items()]
        if isinstance(speed_kmh, (str, bytes)):
            raise TypeError(f"speed_kmh: a number or numbers, not str {speed_kmh!r}")
        speeds = [] if speed_kmh is None else (
            [_number(v, "speed_kmh") for v in speed_kmh]
            if isinstance(speed_kmh, _Sequence)
            else [_number(speed_kmh, "speed_kmh")]
        )
        if objective == "critical_speed":
            if len(speeds) != 2:
                raise ValueError("speed_kmh: the range (A, B) the critical speed is searched over")
            search, speeds = (speeds[0], speeds[1]), []
        elif objective in ("rms", "n_mv"):
            search = None
            if not speeds:
                raise ValueError(f"speed_kmh: the speed (or speeds) of the {objective}")
        else:
            raise ValueError(f"objective `{objective}`: `rms`, `n_mv` or `critical_speed`")
        optimum, value, evaluations, converged, vcrit, met = self._m.optimize(
            bounds, output, speeds, aggregate, _set(set), _track(track, track_file), weighting, constraint,
            float(threshold), search, objective == "n_mv", along,
        )
        out = {
            "optimum": dict(optimum),
            "objective": value,
            "evaluations": evaluations,
            "converged": converged,
        }
        if search is not None or constraint is not None:
            out["critical_speed_kmh"] = vcrit
        if constraint is not None:
            out["margin_met"] = met
        return out
