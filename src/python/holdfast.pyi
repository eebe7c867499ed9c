# Type hints of the holdfast module (src/python/holdfast_module.cpp). Settings are keyword
# arguments named as the CLI's flags with '_' for '-': their names, values and defaults are the
# library's declarations (help(holdfast.search), holdfast.solvers()), so they are typed loosely
# here as **settings.
import os
from typing import Any, Callable, Dict, List, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

PathLike = Union[str, os.PathLike]
SettingValue = Union[int, float, str, bool, None, Sequence[Union[int, float, str]], npt.ArrayLike]
Ids = Union[Sequence[int], npt.NDArray[np.integer]]

class Progress:
    """A search's progress event (see help(holdfast.search))."""

    @property
    def solver(self) -> str: ...
    @property
    def done(self) -> float: ...
    @property
    def total(self) -> float: ...
    @property
    def unit(self) -> str: ...
    @property
    def best(self) -> Optional[float]: ...
    @property
    def best_force_closure(self) -> bool: ...
    @property
    def evaluations(self) -> int: ...
    @property
    def seconds(self) -> float: ...
    @property
    def detail(self) -> str: ...
    @property
    def fraction(self) -> float: ...

class Model:
    """A closed 2D contour or a closed 3D triangle mesh."""

    def __init__(
        self,
        *,
        vertices: Optional[npt.ArrayLike] = None,
        faces: Optional[npt.ArrayLike] = None,
        contour: Optional[npt.ArrayLike] = None,
        name: Optional[str] = None,
    ) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def refine(self) -> int: ...
    @property
    def dimension(self) -> int: ...
    @property
    def element_count(self) -> int: ...
    @property
    def centres(self) -> npt.NDArray[np.float64]: ...
    @property
    def normals(self) -> npt.NDArray[np.float64]: ...
    @property
    def centroid(self) -> npt.NDArray[np.float64]: ...
    @property
    def rho(self) -> float: ...
    @property
    def vertices(self) -> npt.NDArray[np.float64]: ...
    @property
    def faces(self) -> Optional[npt.NDArray[np.int64]]: ...
    @property
    def contour(self) -> Optional[npt.NDArray[np.float64]]: ...
    def info(self) -> Dict[str, Any]: ...

ModelLike = Union[Model, PathLike]

def load_model(path: PathLike, refine: int = 0) -> Model: ...
def info(model: ModelLike, **settings: SettingValue) -> Dict[str, Any]: ...
def evaluate(model: ModelLike, elements: Ids, **settings: SettingValue) -> Dict[str, Any]: ...
def evaluate_contacts(
    model: ModelLike, points: npt.ArrayLike, normals: npt.ArrayLike, **settings: SettingValue
) -> Dict[str, Any]: ...
def check(model: ModelLike, elements: Ids, **settings: SettingValue) -> Dict[str, Any]: ...
def search(
    model: ModelLike,
    points: Optional[int] = None,
    *,
    progress: Optional[Callable[[Progress], Any]] = None,
    **settings: SettingValue,
) -> Dict[str, Any]: ...
def evaluate_many(
    model: ModelLike,
    sets: Union[npt.ArrayLike, Sequence[Sequence[int]]],
    *,
    q2: bool = False,
    threads: int = 0,
    **settings: SettingValue,
) -> Dict[str, npt.NDArray[Any]]: ...
def solvers() -> Dict[str, Any]: ...
def sweep(
    config: Union[PathLike, Dict[str, Any]],
    output: Optional[PathLike] = None,
    *,
    jobs: int = 0,
    resume: bool = False,
    progress: Optional[Callable[[Dict[str, Any]], Any]] = None,
    as_dicts: bool = False,
) -> Any: ...  # a pandas.DataFrame when pandas is installed, else List[Dict[str, Any]]
def read_runs(run_dir: PathLike, *, as_dicts: bool = False) -> Any: ...
def _library_evaluate_seconds(model: Model, elements: Ids, repeat: int, **settings: SettingValue) -> float: ...
