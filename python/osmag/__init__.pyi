# The package's public names are those of osmag._core (see _core.pyi for the reference).
from ._core import FREE as FREE
from ._core import OCCUPIED as OCCUPIED
from ._core import UNKNOWN as UNKNOWN
from ._core import Area as Area
from ._core import AreaCosts as AreaCosts
from ._core import CostTable as CostTable
from ._core import Diagnostic as Diagnostic
from ._core import Error as Error
from ._core import Frame as Frame
from ._core import GridError as GridError
from ._core import Map as Map
from ._core import OccupancyGrid as OccupancyGrid
from ._core import Passage as Passage
from ._core import Planner as Planner
from ._core import PreparedError as PreparedError
from ._core import ProfileError as ProfileError
from ._core import RasterizeError as RasterizeError
from ._core import ReadError as ReadError
from ._core import RenderError as RenderError
from ._core import RootNode as RootNode
from ._core import Route as Route
from ._core import TraversalCosts as TraversalCosts
from ._core import WriteError as WriteError
from ._core import __version__ as __version__
from ._core import builtin_profiles as builtin_profiles
from ._core import check_catalog as check_catalog
from ._core import generate as generate
from ._core import generate_from_yaml as generate_from_yaml
from ._core import load as load
from ._core import loads as loads
from ._core import merge as merge
from ._core import traversal_costs as traversal_costs

__all__: list[str]
