"""The Rust extension behind :mod:`railvib` (use the package's ``load``, ``Model`` and
``explain``)."""

from typing import Any, Dict, List, Optional, Sequence, Tuple

class ModelError(ValueError):
    """A vehicle file that does not load; the message is its rendered diagnostics."""

    #: As ``railvib check --format json`` gives them: ``code``, ``message``, ``severity``,
    #: ``primary`` and ``secondary`` spans, ``notes``, ``help``, ``suggestion``.
    diagnostics: List[Dict[str, Any]]

class AnalysisError(ValueError):
    """A model that cannot be analysed, or an analysis that failed."""

_Set = List[Tuple[str, float]]

class NativeTrack:
    """A track: a spectrum by name, or tables read from files (``track``)."""

    @property
    def name(self) -> str: ...

#: ``(label, x, y, colour "#rrggbb", style)``, the style ``line``, ``dashed``, ``markers`` or
#: ``line-markers``.
_Series = Tuple[str, List[float], List[float], str, str]
#: ``(title, x_label, y_label, log_y, y_range, marks (x, label), bands (low, high, label,
#: colour), series)``.
_Panel = Tuple[
    str,
    str,
    str,
    bool,
    Optional[Tuple[float, float]],
    List[Tuple[float, str]],
    List[Tuple[float, float, str, str]],
    List[_Series],
]

class NativeModel:
    @property
    def name(self) -> str: ...
    @property
    def dofs(self) -> List[str]: ...
    @property
    def inputs(self) -> List[str]: ...
    @property
    def outputs(self) -> List[str]: ...
    @property
    def directions(self) -> List[str]: ...
    @property
    def channels(self) -> List[str]: ...
    @property
    def warnings_json(self) -> str: ...
    @property
    def params(self) -> List[Tuple[str, float, str, bool]]: ...
    def matrices(self, set: _Set) -> List[Tuple[str, Tuple[int, int, List[float]]]]: ...
    def modes(
        self, set: _Set
    ) -> List[Tuple[float, float, float, str, int, bool, List[Tuple[float, float]]]]: ...
    def rms(
        self,
        speed_kmh: float,
        set: _Set,
        track: NativeTrack,
        weighting: Optional[str],
        method: str,
        allow_unconverged: bool,
    ) -> List[float]: ...
    def psd(
        self, speed_kmh: float, fmax: float, df: float, set: _Set, track: NativeTrack,
        weighting: Optional[str],
    ) -> Tuple[List[float], List[List[float]]]: ...
    def frf(
        self, speed_kmh: Optional[float], fmax: float, df: float, set: _Set, quantity: str
    ) -> Tuple[List[float], List[Tuple[str, str, str, List[float], List[float]]]]: ...
    def sweep(
        self, speeds_kmh: Sequence[float], set: _Set, track: NativeTrack, method: str,
        weighting: Optional[str],
    ) -> List[List[float]]: ...
    def comfort(
        self, speed_kmh: float, weighting: str, set: _Set, track: NativeTrack, points: int,
        percentile: str,
    ) -> str: ...
    def comfort_map(
        self, speeds_kmh: Sequence[float], weighting: str, set: _Set, track: NativeTrack,
        body: Optional[str], points: int, percentile: str,
    ) -> str: ...
    def comfort_complete(
        self, speed_kmh: float, weighting: str, set: _Set, track: NativeTrack, percentile: str,
        floor: str, seat_pan: str, seat_back: str,
    ) -> str: ...
    def simulate(
        self, speed_kmh: float, length_m: float, seed: int, set: _Set, track: NativeTrack
    ) -> Tuple[List[float], List[List[float]], List[List[float]]]: ...
    def simulate_profile(
        self, speed_kmh: float, path: str, length_m: Optional[float], set: _Set
    ) -> Tuple[List[float], List[List[float]], List[List[float]]]: ...
    def plot(
        self,
        kind: str,
        out: Optional[str],
        speed_kmh: Optional[float],
        speeds_kmh: Optional[Sequence[float]],
        fmax: float,
        df: float,
        set: _Set,
        track: NativeTrack,
        weighting: Optional[str],
        count: int,
        along: Optional[str],
    ) -> Optional[Tuple[str, List[_Panel]]]: ...

    def stability(
        self, speeds_kmh: Sequence[float], set: _Set
    ) -> List[Tuple[float, float, str, List[Tuple[float, float]]]]: ...
    def critical_speed(
        self, lo_kmh: float, hi_kmh: float, threshold: float, set: _Set, gradient: bool
    ) -> Tuple[str, float, float, float, str, List[Tuple[str, float]]]: ...
    def optimize(
        self,
        params: List[Tuple[str, float, float]],
        output: Optional[str],
        speeds_kmh: List[float],
        aggregate: str,
        set: _Set,
        track: NativeTrack,
        weighting: Optional[str],
        constraint: Optional[str],
        threshold: float,
        search: Optional[Tuple[float, float]],
        n_mv: bool,
        along: Optional[str],
    ) -> Tuple[List[Tuple[str, float]], float, int, bool, Optional[float], Optional[bool]]: ...

def load(name_or_path: str) -> NativeModel: ...
def models() -> List[str]: ...
def version() -> str: ...
def explain(code: Optional[str] = None) -> str: ...
def cli(argv: List[str]) -> int: ...
def profile_spectrum(path: str, channel: str, segment_m: float) -> Tuple[List[float], List[float], str]: ...
def track(name: str, files: Optional[List[Tuple[Optional[str], str]]]) -> NativeTrack: ...
