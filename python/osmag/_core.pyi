# Hand-written stubs of osmag._core, the compiled half of the package: the API reference
# (docs/python.md walks through it). Coordinates are in the map's local frame (x east,
# y north, metres, origin at the root node) unless a name says lat/lon.
import os
from typing import Any, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

PathLike = Union[str, bytes, os.PathLike[str], os.PathLike[bytes]]
Reference = Union[str, int]
Place = Sequence[float]

FREE: int
OCCUPIED: int
UNKNOWN: int

class Error(Exception): ...

class ReadError(Error):
    """A map that cannot be read (missing, not well-formed OSM XML): "file:line: problem"."""

    file: str
    line: int
    problem: str

class WriteError(Error): ...
class ProfileError(Error, ValueError): ...

class GridError(Error, ValueError):
    file: str
    line: int
    problem: str

class RenderError(Error, ValueError): ...
class RasterizeError(Error, ValueError): ...

class PreparedError(Error):
    kind: str  # unreadable, not_prepared, version, truncated, corrupt, stale, mismatch, unsupported

class Frame:
    """The local East-North-Up frame at an origin (WGS84 ellipsoid, height 0)."""

    def __init__(self, origin_lat: float, origin_lon: float) -> None: ...
    @property
    def origin(self) -> tuple[float, float]: ...
    @overload
    def to_local(self, lat: float, lon: float) -> tuple[float, float]: ...
    @overload
    def to_local(self, latlon: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """(N, 2) lat, lon → (N, 2) float64 x, y."""
    @overload
    def to_latlon(self, x: float, y: float) -> tuple[float, float]: ...
    @overload
    def to_latlon(self, xy: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """(N, 2) x, y → (N, 2) float64 lat, lon."""

class RootNode:
    @property
    def ref(self) -> str: ...
    @property
    def id(self) -> int: ...
    @property
    def lat(self) -> float: ...
    @property
    def lon(self) -> float: ...

class Area:
    """An area (a way tagged osmAG:type=area). Keeps its Map alive."""

    @property
    def ref(self) -> str:
        """'way/<id>'."""
    @property
    def id(self) -> int: ...
    @property
    def osmag_id(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def type(self) -> str:
        """room, corridor, stairs, elevator, structure, inner or unknown."""
    @property
    def levels(self) -> list[float]: ...
    @property
    def level_text(self) -> str: ...
    @property
    def height(self) -> float | None: ...
    @property
    def parent(self) -> Area | None: ...
    @property
    def children(self) -> list[Area]: ...
    @property
    def passages(self) -> list[Passage]: ...
    @property
    def tags(self) -> dict[str, str]: ...
    @property
    def polygon(self) -> npt.NDArray[np.float64]:
        """(N, 2) float64, local metres, without the closing repeat."""
    @property
    def node_ids(self) -> list[int]: ...
    @property
    def is_leaf(self) -> bool: ...
    @property
    def closed(self) -> bool: ...
    @property
    def line(self) -> int: ...
    @property
    def map(self) -> Map: ...
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...

class Passage:
    """A passage (a way tagged osmAG:type=passage) between two areas. Keeps its Map alive."""

    @property
    def ref(self) -> str: ...
    @property
    def id(self) -> int: ...
    @property
    def osmag_id(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def from_area(self) -> Area | None:
        """None when osmAG:from does not resolve."""
    @property
    def to_area(self) -> Area | None: ...
    @property
    def from_text(self) -> str: ...
    @property
    def to_text(self) -> str: ...
    @property
    def levels(self) -> list[float]: ...
    @property
    def level(self) -> float | None:
        """The passage's level when it has exactly one, else None."""
    @property
    def level_text(self) -> str: ...
    @property
    def points(self) -> npt.NDArray[np.float64]:
        """(N, 2) float64, local metres; (2, 2) for an ordinary door."""
    @property
    def node_ids(self) -> list[int]: ...
    @property
    def tags(self) -> dict[str, str]: ...
    @property
    def line(self) -> int: ...
    @property
    def map(self) -> Map: ...
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...

class Diagnostic:
    @property
    def code(self) -> str: ...
    @property
    def severity(self) -> str:
        """'info', 'warning' or 'error'."""
    @property
    def message(self) -> str: ...
    @property
    def elements(self) -> list[str]: ...
    @property
    def file(self) -> str: ...
    @property
    def line(self) -> int: ...
    @property
    def location(self) -> tuple[float, float, str] | None:
        """(x, y, level text) in the local frame."""
    @property
    def values(self) -> dict[str, float]: ...
    def to_dict(self) -> dict[str, Any]: ...

class OccupancyGrid:
    """Cells (height, width) uint8: FREE 0, OCCUPIED 1, UNKNOWN 2; row 0 is the bottom row."""

    def __init__(
        self,
        cells: npt.ArrayLike,
        resolution: float,
        origin: tuple[float, float] | tuple[float, float, float] | None = None,
    ) -> None: ...
    @staticmethod
    def read(yaml_path: PathLike) -> OccupancyGrid: ...
    @property
    def cells(self) -> npt.NDArray[np.uint8]: ...
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def resolution(self) -> float: ...
    @property
    def origin(self) -> tuple[float, float, float]: ...
    def count(self, value: int) -> int: ...
    def save(self, yaml_path: PathLike, overwrite: bool = False) -> None: ...
    def __array__(self, dtype: Any = None, copy: bool | None = None) -> npt.NDArray[Any]: ...

class Map:
    """An osmAG map: the document as read and its area graph. Read-only."""

    @property
    def path(self) -> str: ...
    @property
    def areas(self) -> list[Area]: ...
    @property
    def passages(self) -> list[Passage]: ...
    @property
    def levels(self) -> list[float]: ...
    @property
    def root(self) -> RootNode | None: ...
    @property
    def root_areas(self) -> list[Area]: ...
    @property
    def leaves(self) -> list[Area]: ...
    @property
    def frame(self) -> Frame: ...
    @property
    def diagnostics(self) -> list[Diagnostic]: ...
    def area(self, ref: Reference) -> Area:
        """'way/-1', an osmAG:id, a way id or a name; KeyError when no area or several match."""
    def passage(self, ref: Reference) -> Passage: ...
    def areas_on_level(self, level: float) -> list[Area]: ...
    def elevation(self, level: float) -> float: ...
    def save(self, path: PathLike, overwrite: bool = False) -> None: ...
    def to_xml(self) -> str: ...
    def validate(
        self,
        checks: str | Sequence[str] | None = None,
        *,
        outside_tolerance_m: float = 0.01,
        boundary_tolerance_m: float = 0.01,
        overlap_tolerance_m2: float = 0.01,
        duplicate_tolerance_m: float = 0.01,
        measure_areas: bool = True,
    ) -> list[Diagnostic]: ...
    def diagnostics_geojson(self, diagnostics: Sequence[Diagnostic] | None = None) -> dict[str, Any]:
        """The GeoJSON error layer of `osmag validate --geojson` (default: of validate())."""
    def render_svg(
        self,
        level: float | Sequence[float] | None = None,
        route: Route | None = None,
        diagnostics: bool | Sequence[Diagnostic] = False,
        *,
        width: int = 1600,
        height: int = 0,
        leaves_only: bool = False,
        labels: bool = True,
        legend: bool = True,
        title: str = "",
        min_severity: str = "warning",
    ) -> str: ...
    def render_png(
        self,
        level: float | Sequence[float] | None = None,
        route: Route | None = None,
        diagnostics: bool | Sequence[Diagnostic] = False,
        *,
        width: int = 1600,
        height: int = 0,
        leaves_only: bool = False,
        labels: bool = True,
        legend: bool = True,
        title: str = "",
        min_severity: str = "warning",
    ) -> bytes: ...
    def to_geojson(
        self, level: float | None = None, *, leaves_only: bool = False, areas: bool = True, passages: bool = True
    ) -> dict[str, Any]: ...
    def rasterize(
        self, level: float, resolution: float = 0.05, *, wall: float = 0.15, closed_doors: bool = False
    ) -> OccupancyGrid: ...

def load(
    path: PathLike, *, origin: tuple[float, float] | None = None, default_floor_height: float = 3.0
) -> Map: ...
def loads(
    text: str | bytes,
    *,
    source_name: str = "<string>",
    origin: tuple[float, float] | None = None,
    default_floor_height: float = 3.0,
) -> Map: ...
def check_catalog() -> list[dict[str, Any]]: ...

class Route:
    @property
    def found(self) -> bool: ...
    @property
    def reason(self) -> str:
        """'plan.found', 'plan.no_route', 'plan.start_outside_map', …"""
    @property
    def message(self) -> str: ...
    @property
    def length_m(self) -> float | None:
        """3D length of the path; None when no route was found (so are the other numbers)."""
    @property
    def unrefined_length_m(self) -> float | None: ...
    @property
    def cost(self) -> float | None: ...
    @property
    def time_s(self) -> float | None: ...
    @property
    def climbed_m(self) -> float | None: ...
    @property
    def areas(self) -> list[Area]: ...
    @property
    def passages(self) -> list[Passage]: ...
    @property
    def path(self) -> npt.NDArray[np.float64]:
        """(N, 4) float64: x, y, z, level; (0, 4) when not found."""
    @property
    def start_area(self) -> Area | None: ...
    @property
    def goal_area(self) -> Area | None: ...
    @property
    def hierarchical(self) -> bool: ...
    @property
    def refinement(self) -> str: ...
    @property
    def expanded(self) -> int: ...
    def to_dict(self) -> dict[str, Any]: ...
    def to_geojson(self) -> dict[str, Any]: ...
    def __bool__(self) -> bool: ...

class Planner:
    """Routes on a map for a robot profile. plan and plan_many may run from many threads."""

    def __init__(
        self,
        map: Map,
        profile: str | os.PathLike[str] | dict[str, Any] = "pedestrian",
        *,
        hierarchy: bool = True,
        refine: bool = True,
        snap_distance_m: float = 1e-4,
    ) -> None: ...
    @property
    def map(self) -> Map: ...
    @property
    def profile(self) -> str: ...
    @property
    def stats(self) -> dict[str, float]: ...
    @property
    def diagnostics(self) -> list[Diagnostic]: ...
    def plan(self, start: Place, goal: Place, *, latlon: bool = False, flat: bool = False) -> Route: ...
    def plan_many(
        self,
        starts: npt.ArrayLike,
        goals: npt.ArrayLike,
        *,
        latlon: bool = False,
        flat: bool = False,
        threads: int = 0,
    ) -> list[Route]: ...
    def locate(self, point: Place, *, latlon: bool = False) -> Area | None: ...
    def block(self, ref: Reference) -> list[str]: ...
    def unblock(self, ref: Reference) -> list[str]: ...
    def unblock_all(self) -> None: ...
    def table(
        self,
        sources: npt.ArrayLike,
        destinations: npt.ArrayLike | None = None,
        *,
        latlon: bool = False,
        threads: int = 0,
    ) -> CostTable:
        """Many-to-many costs: (S, 3) sources × (D, 3) destinations (default: the sources)."""
    def save_prepared(self, path: str | os.PathLike[str], *, overwrite: bool = False) -> None:
        """Writes the precomputation to a prepared planner file (osmag prepare)."""
    @staticmethod
    def load_prepared(
        path: str | os.PathLike[str],
        *,
        profile: str | os.PathLike[str] | dict[str, Any] | None = None,
        refine: bool = True,
        snap_distance_m: float = 1e-4,
        check_source: bool = True,
        huge_pages: bool = False,
    ) -> Planner:
        """A planner from a prepared file; its map holds the graph and the ways' tags only."""
    def _plan_loop(self, start: Place, goal: Place, repeats: int) -> float: ...

class CostTable:
    """Planner.table's result: each cell is what plan() between the two points finds."""

    @property
    def shape(self) -> tuple[int, int]: ...
    @property
    def found(self) -> npt.NDArray[np.bool_]:
        """(S, D) bool."""
    @property
    def cost(self) -> npt.NDArray[np.float64]:
        """(S, D) float64, plan().cost; inf where no route."""
    @property
    def length_m(self) -> npt.NDArray[np.float64]:
        """(S, D) float64 metres through the crossing points (plan().unrefined_length_m); inf where no route."""
    @property
    def time_s(self) -> npt.NDArray[np.float64]: ...
    @property
    def reasons(self) -> list[list[str]]: ...
    @property
    def source_areas(self) -> list[Area | None]: ...
    @property
    def destination_areas(self) -> list[Area | None]: ...

def builtin_profiles() -> list[str]: ...

class AreaCosts:
    @property
    def area(self) -> Area: ...
    @property
    def passages(self) -> list[Passage]: ...
    @property
    def crossing_points(self) -> npt.NDArray[np.float64]:
        """(n, 2) float64."""
    @property
    def matrix(self) -> npt.NDArray[np.float64]:
        """(n, n) float64 metres; inf where unreachable."""
    @property
    def passage_status(self) -> list[str | None]: ...
    @property
    def reasons(self) -> list[list[str | None]]: ...
    @property
    def problems(self) -> list[Diagnostic]: ...
    def path(self, i: int, j: int) -> npt.NDArray[np.float64]: ...
    def __len__(self) -> int: ...

class TraversalCosts:
    @property
    def areas(self) -> list[AreaCosts]: ...
    @property
    def radius(self) -> float: ...
    @property
    def stats(self) -> dict[str, Any]: ...
    def of(self, area: Area | str) -> AreaCosts: ...
    def __getitem__(self, area: Area | str) -> AreaCosts: ...
    def __len__(self) -> int: ...

def traversal_costs(map: Map, radius: float = 0.0, *, snap_distance: float = 0.01) -> TraversalCosts: ...
def generate(
    grid: npt.ArrayLike | OccupancyGrid,
    resolution: float | None = None,
    origin: tuple[float, float] | tuple[float, float, float] | None = None,
    *,
    level: str | float = "1",
    height: float = 3.0,
    name_prefix: str = "",
    geo_origin: tuple[float, float] | None = None,
    yaw_deg: float = 0.0,
    door_width: float = 1.2,
    max_door_width: float = 2.0,
    min_wall_run: float = 0.5,
    min_region_area: float = 1.0,
    min_obstacle: float = 0.05,
    spur_width: float = 0.15,
    min_area: float = 2.0,
    wall_tolerance_px: float = 1.0,
    corridor_aspect: float = 3.0,
) -> Map: ...
def generate_from_yaml(
    yaml_path: PathLike,
    *,
    level: str | float = "1",
    height: float = 3.0,
    name_prefix: str = "",
    geo_origin: tuple[float, float] | None = None,
    yaw_deg: float = 0.0,
    door_width: float = 1.2,
    max_door_width: float = 2.0,
    min_wall_run: float = 0.5,
    min_region_area: float = 1.0,
    min_obstacle: float = 0.05,
    spur_width: float = 0.15,
    min_area: float = 2.0,
    wall_tolerance_px: float = 1.0,
    corridor_aspect: float = 3.0,
) -> Map: ...
def merge(maps: Sequence[Map], *, snap: float = 0.05) -> Map: ...
