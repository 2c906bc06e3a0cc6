"""Static geometry of the simulator: line segments, built from polygons or from an
occupancy grid in the map_server format.

Everything static is a segment so that ray casting and contact checks stay exact (no
rasterised distance field). A coarse bucket grid answers "which segments lie within r of
this point" without touching every segment of a large map.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from pathlib import Path

import numpy as np


def point_segment_distance(point: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Euclidean distance (m) from one point to each segment (S)."""
    e = ends - starts
    a = point - starts
    ee = np.einsum("ij,ij->i", e, e)
    s = np.clip(np.einsum("ij,ij->i", a, e) / np.where(ee > 0.0, ee, 1.0), 0.0, 1.0)
    d = a - s[:, None] * e
    return np.sqrt(np.einsum("ij,ij->i", d, d))


def closest_points(points: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Closest point of each segment (S) to each point (P): P x S x 2."""
    e = (ends - starts)[None, :, :]
    a = points[:, None, :] - starts[None, :, :]
    ee = np.sum(e * e, axis=2)
    s = np.clip(np.sum(a * e, axis=2) / np.where(ee > 0.0, ee, 1.0), 0.0, 1.0)
    return starts[None, :, :] + s[:, :, None] * e


class World:
    """Static obstacles as segments ``((x0, y0), (x1, y1))`` in the world frame (m).

    ``cell`` is the bucket size (m) of the spatial index used by :meth:`segments_within`.
    """

    def __init__(self, segments: Iterable[Sequence[Sequence[float]]] = (), cell: float = 2.0):
        seg = np.asarray(list(segments), dtype=float).reshape(-1, 2, 2)
        self.starts = np.ascontiguousarray(seg[:, 0, :])
        self.ends = np.ascontiguousarray(seg[:, 1, :])
        if cell <= 0.0:
            raise ValueError(f"cell must be > 0 (got {cell})")
        self.cell = float(cell)
        self._build_index()

    @classmethod
    def from_polygons(cls, polygons: Iterable[Sequence[Sequence[float]]], closed: bool = True, **kw) -> World:
        """Each polygon is a list of vertices; its edges (closing edge too when ``closed``)
        become segments. An open polyline (a single wall) is a polygon with closed=False."""
        segments = []
        for poly in polygons:
            pts = [tuple(map(float, p)) for p in poly]
            n = len(pts)
            last = n if closed and n > 2 else n - 1
            segments += [(pts[i], pts[(i + 1) % n]) for i in range(last)]
        return cls(segments, **kw)

    def __len__(self) -> int:
        return len(self.starts)

    @property
    def segments(self) -> np.ndarray:
        """All segments, S x 2 x 2."""
        return np.stack([self.starts, self.ends], axis=1)

    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of the geometry (m); zeros when empty."""
        if not len(self):
            return (0.0, 0.0, 0.0, 0.0)
        pts = np.concatenate([self.starts, self.ends])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))

    def _build_index(self) -> None:
        """CSR bucket grid: every segment is listed in each cell its bounding box covers."""
        n = len(self)
        self._lo = np.zeros(2)
        self._shape = (1, 1)
        if n == 0:
            self._cell_start = np.zeros(2, dtype=np.int64)
            self._items = np.zeros(0, dtype=np.int64)
            return
        xmin, ymin, xmax, ymax = self.bounds()
        self._lo = np.array([xmin, ymin])
        nx = int(math.floor((xmax - xmin) / self.cell)) + 1
        ny = int(math.floor((ymax - ymin) / self.cell)) + 1
        self._shape = (ny, nx)
        lo = np.minimum(self.starts, self.ends)
        hi = np.maximum(self.starts, self.ends)
        c0 = np.floor((lo - self._lo) / self.cell).astype(np.int64)
        c1 = np.floor((hi - self._lo) / self.cell).astype(np.int64)
        c0 = np.clip(c0, 0, [nx - 1, ny - 1])
        c1 = np.clip(c1, 0, [nx - 1, ny - 1])
        cells, owners = [], []
        for i in range(n):
            xs = np.arange(c0[i, 0], c1[i, 0] + 1)
            ys = np.arange(c0[i, 1], c1[i, 1] + 1)
            flat = (ys[:, None] * nx + xs[None, :]).ravel()
            cells.append(flat)
            owners.append(np.full(flat.size, i, dtype=np.int64))
        cells = np.concatenate(cells)
        owners = np.concatenate(owners)
        order = np.argsort(cells, kind="stable")
        self._items = owners[order]
        counts = np.bincount(cells, minlength=nx * ny)
        self._cell_start = np.concatenate([[0], np.cumsum(counts)])

    def segments_within(self, point: Sequence[float], radius: float) -> np.ndarray:
        """Indices (sorted) of the segments whose distance to ``point`` is <= radius."""
        if not len(self):
            return np.zeros(0, dtype=np.int64)
        p = np.asarray(point, dtype=float)
        ny, nx = self._shape
        c0 = np.floor((p - radius - self._lo) / self.cell).astype(np.int64)
        c1 = np.floor((p + radius - self._lo) / self.cell).astype(np.int64)
        x0, x1 = max(int(c0[0]), 0), min(int(c1[0]), nx - 1)
        y0, y1 = max(int(c0[1]), 0), min(int(c1[1]), ny - 1)
        if x0 > x1 or y0 > y1:
            return np.zeros(0, dtype=np.int64)
        parts = [self._items[self._cell_start[y * nx + x0]:self._cell_start[y * nx + x1 + 1]] for y in range(y0, y1 + 1)]
        cand = np.unique(np.concatenate(parts))
        if not cand.size:
            return cand
        keep = point_segment_distance(p, self.starts[cand], self.ends[cand]) <= radius
        return cand[keep]


class LocalSegments:
    """The segments within ``radius`` of a moving point, recomputed only when the point has
    moved more than ``margin`` since the last query (the set is computed for radius+margin,
    so it always contains every segment within radius: culling never changes a result)."""

    def __init__(self, world: World, radius: float, margin: float = 1.0):
        self.world, self.radius, self.margin = world, float(radius), float(margin)
        self._center = None
        self.version = 0  # bumped whenever the set is recomputed
        self.indices = np.zeros(0, dtype=np.int64)
        self.starts = np.zeros((0, 2))
        self.ends = np.zeros((0, 2))

    def update(self, point: Sequence[float]) -> LocalSegments:
        x, y = float(point[0]), float(point[1])
        c = self._center
        if c is None or math.hypot(x - c[0], y - c[1]) > self.margin:
            self._center = (x, y)
            self.version += 1
            self.indices = self.world.segments_within((x, y), self.radius + self.margin)
            self.starts = self.world.starts[self.indices]
            self.ends = self.world.ends[self.indices]
        return self


def _read_pgm(path: Path) -> np.ndarray:
    """Binary (P5) or ASCII (P2) PGM as a 2D uint array (row 0 at the top)."""
    data = path.read_bytes()
    tokens, pos = [], 0
    while len(tokens) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while end < len(data) and not data[end:end + 1].isspace():
            end += 1
        tokens.append(data[pos:end])
        pos = end
    magic, w, h, maxval = tokens[0], int(tokens[1]), int(tokens[2]), int(tokens[3])
    if magic == b"P5":
        pos += 1  # exactly one whitespace byte before the raster
        dtype = np.uint8 if maxval < 256 else np.dtype(">u2")
        img = np.frombuffer(data, dtype=dtype, count=w * h, offset=pos).reshape(h, w)
    elif magic == b"P2":
        img = np.array(data[pos:].split()[: w * h], dtype=np.int64).reshape(h, w)
    else:
        raise ValueError(f"{path}: not a PGM (magic {magic!r})")
    return img.astype(np.float64) / maxval


def _read_image(path: Path) -> np.ndarray:
    """Grey levels in [0, 1] (H x W, row 0 at the top); colour images are averaged."""
    if path.suffix.lower() in (".pgm", ".pnm"):
        return _read_pgm(path)
    import matplotlib.image as mpimg

    img = np.asarray(mpimg.imread(str(path)), dtype=np.float64)
    if img.dtype.kind in "ui" or img.max() > 1.0:
        img = img / 255.0
    if img.ndim == 3:
        img = img[:, :, :3].mean(axis=2)
    return img


def _runs(edges: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Maximal runs of True along axis 1: (line index, first, one-past-last)."""
    padded = np.zeros((edges.shape[0], edges.shape[1] + 2), dtype=np.int8)
    padded[:, 1:-1] = edges
    d = np.diff(padded, axis=1)
    rows, first = np.nonzero(d == 1)
    _, last = np.nonzero(d == -1)
    return rows, first, last


def grid_segments(occupied: np.ndarray, resolution: float, origin=(0.0, 0.0, 0.0)) -> list:
    """Boundary of the occupied cells as segments, collinear edges merged into runs.

    ``occupied`` is H x W with row 0 at the TOP of the image (map_server convention);
    ``origin`` is the world pose (x, y, yaw) of the lower-left corner of the lower-left cell.
    """
    occ = np.flipud(np.asarray(occupied, dtype=bool))  # row j now spans y in [j, j+1] cells
    h, w = occ.shape
    pad = np.zeros((h + 2, w + 2), dtype=bool)
    pad[1:-1, 1:-1] = occ
    horizontal = pad[1:, 1:-1] != pad[:-1, 1:-1]   # (h+1) x w: edge at y=j between rows j-1, j
    vertical = pad[1:-1, 1:] != pad[1:-1, :-1]     # h x (w+1): edge at x=i between cols i-1, i
    pts = []
    y, x0, x1 = _runs(horizontal)
    pts.append(np.stack([x0, y, x1, y], axis=1))
    x, y0, y1 = _runs(vertical.T)
    pts.append(np.stack([x, y0, x, y1], axis=1))
    cells = np.concatenate(pts).astype(np.float64) * resolution
    ox, oy, oyaw = (float(v) for v in origin)
    c, s = math.cos(oyaw), math.sin(oyaw)
    xa = ox + c * cells[:, 0] - s * cells[:, 1]
    ya = oy + s * cells[:, 0] + c * cells[:, 1]
    xb = ox + c * cells[:, 2] - s * cells[:, 3]
    yb = oy + s * cells[:, 2] + c * cells[:, 3]
    return [((a, b), (cc, d)) for a, b, cc, d in zip(xa, ya, xb, yb)]


def load_map(yaml_path, unknown_as_occupied: bool = False, cell: float = 2.0) -> World:
    """An occupancy grid in the map_server format (YAML: image, resolution, origin, negate,
    occupied_thresh, free_thresh) as a World of boundary segments. A pixel is occupied when
    its occupancy p = (1 - grey) (grey if negate) exceeds occupied_thresh; pixels between
    the thresholds are unknown, free unless ``unknown_as_occupied``."""
    import yaml

    yaml_path = Path(yaml_path)
    meta = yaml.safe_load(yaml_path.read_text())
    for key in ("image", "resolution", "origin"):
        if key not in meta:
            raise ValueError(f"{yaml_path}: map YAML lacks '{key}'")
    resolution = float(meta["resolution"])
    if resolution <= 0.0:
        raise ValueError(f"{yaml_path}: resolution must be > 0 (got {resolution})")
    image = Path(meta["image"])
    if not image.is_absolute():
        image = yaml_path.parent / image
    grey = _read_image(image)
    p = grey if int(meta.get("negate", 0)) else 1.0 - grey
    occupied = p > float(meta.get("occupied_thresh", 0.65))
    if unknown_as_occupied:
        occupied |= p >= float(meta.get("free_thresh", 0.196))
    origin = list(meta["origin"]) + [0.0] * (3 - len(meta["origin"]))
    return World(grid_segments(occupied, resolution, origin[:3]), cell=cell)


__all__ = ["World", "LocalSegments", "load_map", "grid_segments", "point_segment_distance", "closest_points"]
