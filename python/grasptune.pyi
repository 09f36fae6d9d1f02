# Type stubs of the grasptune extension module (python/*.cpp).
from os import PathLike
from typing import Any, Callable, Sequence

import numpy as np
import numpy.typing as npt

__version__: str
joint_names: list[str]

_Path = str | PathLike[str]

class Dataset:
    def __init__(
        self,
        images: npt.NDArray[np.uint8],
        joints: npt.ArrayLike,
        grasp_class: npt.ArrayLike,
        view_azimuth_deg: npt.ArrayLike,
        action: npt.ArrayLike,
        frame: npt.ArrayLike,
        class_names: Sequence[str],
        view_elevation_deg: npt.ArrayLike | None = None,
        joint_names: Sequence[str] | None = None,
        source: str = "<python>",
    ) -> None: ...
    def __len__(self) -> int: ...
    @property
    def images(self) -> npt.NDArray[np.uint8]: ...  # (N, H, W), read-only
    @property
    def joints(self) -> npt.NDArray[np.float32]: ...  # (N, 16) degrees
    @property
    def grasp_class(self) -> npt.NDArray[np.int32]: ...  # (N,) index into class_names
    @property
    def view_azimuth_deg(self) -> npt.NDArray[np.float32]: ...
    @property
    def view_elevation_deg(self) -> npt.NDArray[np.float32]: ...
    @property
    def action(self) -> npt.NDArray[np.int32]: ...
    @property
    def frame(self) -> npt.NDArray[np.int32]: ...
    @property
    def class_names(self) -> list[str]: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def seed(self) -> int: ...
    @property
    def version(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def generator_options(self) -> dict[str, Any]: ...
    def subset(
        self,
        *,
        classes: Sequence[str] | None = None,  # class names
        views: Sequence[float] | None = None,  # view azimuths, degrees
        actions: Sequence[int] | None = None,  # action indices within their class
    ) -> Dataset: ...

class Estimate:
    def __len__(self) -> int: ...
    @property
    def angles(self) -> npt.NDArray[np.float32]: ...  # (N, 16) degrees
    @property
    def grasp_class(self) -> npt.NDArray[np.int32]: ...  # (N,) index into class_names
    @property
    def class_names(self) -> list[str]: ...
    @property
    def view(self) -> npt.NDArray[np.float32]: ...  # (N,) azimuth of the selected module
    @property
    def elevation(self) -> npt.NDArray[np.float32]: ...
    @property
    def module(self) -> npt.NDArray[np.int32]: ...  # (N,) index of the selected module
    @property
    def module_labels(self) -> list[str]: ...
    @property
    def errors(self) -> npt.NDArray[np.float32]: ...  # (N, modules)
    @property
    def angle_sd(self) -> npt.NDArray[np.float32]: ...  # (N, 16) most probable kernel's SD
    @property
    def mixture_sd(self) -> npt.NDArray[np.float32]: ...  # (N, 16) whole mixture's SD
    @property
    def mixture_priors(self) -> npt.NDArray[np.float32] | None: ...  # (N, K) with mixture=True
    @property
    def mixture_means(self) -> npt.NDArray[np.float32] | None: ...  # (N, K, 16)
    @property
    def mixture_sds(self) -> npt.NDArray[np.float32] | None: ...  # (N, K, 16)
    @property
    def frame_box(self) -> npt.NDArray[np.int32] | None: ...  # (N, 4) x, y, width, height where the model normalises

class Model:
    # images: (N, H, W) or (H, W) of any size, read as `grasptune estimate`
    # and the C++ API read a PNG: a model trained with image normalisation
    # (preset best) finds the hand in each and brings it to its canonical
    # framing and intensity (Estimate.frame_box: where it was); an image
    # without a hand region (or with two) raises ValueError naming it. A model
    # without normalisation fits each image to image_size.
    def estimate(
        self,
        images: npt.NDArray[np.uint8] | npt.NDArray[np.floating],
        *,
        soft: float | None = None,
        threads: int = 0,
        mixture: bool = False,
        sequence: float | None = None,
    ) -> Estimate: ...
    def save(self, path: _Path) -> None: ...
    def describe(self) -> str: ...
    @property
    def source(self) -> str: ...  # the file it was read from, or "<trained>"
    @property
    def image_size(self) -> tuple[int, int]: ...  # (width, height)
    @property
    def class_names(self) -> list[str]: ...
    @property
    def views(self) -> list[float]: ...
    @property
    def module_labels(self) -> list[str]: ...
    @property
    def info(self) -> dict[str, Any]: ...

def generate(
    *,
    classes: Sequence[str] | None = None,
    views: Sequence[float] | None = None,
    elevations: Sequence[float] | None = None,
    actions: int | None = None,
    frames: int | None = None,
    size: tuple[int, int] | None = None,
    seed: int | None = None,
    dataset: str = "paper",
    hand: str | None = None,
    threads: int = 0,
    noise_deg: float | None = None,
    supersample: int | None = None,
    render_object: bool = False,
    grasp_table: _Path | None = None,  # JSON grasp table: adds or replaces classes (docs/grasp-tables.md)
    progress: bool = True,
) -> Dataset: ...
def save_dataset(dataset: Dataset, path: _Path) -> None: ...
def load_dataset(path: _Path) -> Dataset: ...
def train(
    dataset: Dataset,
    *,
    classes: Sequence[str] | None = None,
    views: Sequence[float] = ...,
    elevation: float = 0.0,
    split: str | tuple[int, int, int] = (5, 5, 10),
    seed: int = 1,
    components: int = 30,
    features: str = "pca",
    preset: str = "best",
    quick: bool = False,
    threads: int = 0,
    mdn_hidden: Sequence[int] | None = None,
    mdn_kernels: Sequence[int] | None = None,
    mlp_hidden: Sequence[int] | None = None,
    mdn_optimizer: str | None = None,
    mdn_select: str | None = None,
    mdn_skip: str | None = None,
    mdn_iterations: int | None = None,
    mlp_iterations: int | None = None,
    mdn_patience: int | None = None,
    mlp_patience: int | None = None,
    progress: bool = True,
) -> Model: ...
def load_model(path: _Path) -> Model: ...
def evaluate(
    model: Model,
    dataset: Dataset,
    *,
    views: Sequence[float] | None = None,
    paper: str | None = None,
    soft: float | None = None,
    threads: int = 0,
) -> dict[str, Any]: ...  # what `grasptune eval --json` writes
def read_png(path: _Path, *, size: tuple[int, int] | None = None) -> npt.NDArray[np.uint8]: ...  # (H, W)

# The paper's experiments as `grasptune reproduce` runs them, option for
# option, writing the same files into `out`; returns results.json as a dict.
# progress(kind, text, done, total): kind is "generating", "dataset",
# "status", "repeat_done" or "warning"; an exception it raises (or Ctrl-C)
# cancels the run after the current step, keeping finished runs in `cache`.
def reproduce(
    out: _Path = "out",
    *,
    cache: _Path = "cache",
    datasets: Sequence[str] | None = None,
    methods: Sequence[str] | None = None,
    presets: Sequence[str] = ("best", "paper"),
    experiments: Sequence[str] | None = None,
    views: Sequence[float] | None = None,
    split: tuple[int, int, int] = (5, 5, 10),
    seed: int = 1,
    repeats: int = 5,
    actions: int = 0,
    frames: int = 0,
    components: int = 30,
    features: str = "pca",
    hand: str | None = None,
    grasp_table: str | None = None,
    scatter: str = "synergy",
    threads: int = 0,
    quick: bool = False,
    fresh: bool = False,
    robust: bool = True,
    progress: Callable[[str, str, int, int], None] | None = None,
) -> dict[str, Any]: ...
