"""The Rust extension behind :mod:`railvib` (use the package's ``load`` and ``Model``)."""

from typing import Any, Dict, List, Optional, Sequence, Tuple

class ModelError(ValueError):
    """A vehicle file that does not load; the message is its rendered diagnostics."""

    #: As ``railvib check --format json`` gives them: ``code``, ``message``, ``severity``,
    #: ``primary`` and ``secondary`` spans, ``notes``, ``help``, ``suggestion``.
    diagnostics: List[Dict[str, Any]]

class AnalysisError(ValueError):
    """A model that cannot be analysed, or an analysis that failed."""

_Set = List[Tuple[str, float]]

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
        track_name: str,
        weighting: Optional[str],
        method: str,
        allow_unconverged: bool,
    ) -> List[float]: ...
    def psd(
        self, speed_kmh: float, fmax: float, df: float, set: _Set, track_name: str,
        weighting: Optional[str],
    ) -> Tuple[List[float], List[List[float]]]: ...
    def sweep(
        self, speeds_kmh: Sequence[float], set: _Set, track_name: str, method: str,
        weighting: Optional[str],
    ) -> List[List[float]]: ...
    def comfort(
        self, speed_kmh: float, weighting: str, set: _Set, track_name: str, points: int
    ) -> str: ...
    def simulate(
        self, speed_kmh: float, length_m: float, seed: int, set: _Set, track_name: str
    ) -> Tuple[List[float], List[List[float]], List[List[float]]]: ...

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
        track_name: str,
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
