"""Static geometry: polygons, spatial queries and map_server occupancy grids."""

import math

import numpy as np
import pytest
from dynamic_gap.sim import Lidar, World, load_map


def as_set(world):
    return {tuple(np.round(np.concatenate(s), 9)) for s in world.segments}


def canon(segments):
    out = set()
    for (a, b), (c, d) in segments:
        p, q = (a, b), (c, d)
        out.add(tuple(np.round(p + q if p <= q else q + p, 9)))
    return out


def canon_world(world):
    return canon([((float(s[0, 0]), float(s[0, 1])), (float(s[1, 0]), float(s[1, 1]))) for s in world.segments])


def test_polygon_edges_and_open_polylines():
    w = World.from_polygons([[(0, 0), (2, 0), (2, 1)]])
    assert len(w) == 3
    w = World.from_polygons([[(0, 0), (2, 0), (2, 1)]], closed=False)
    assert len(w) == 2
    assert w.bounds() == (0.0, 0.0, 2.0, 1.0)


def test_segments_within_is_exact():
    rng = np.random.default_rng(1)
    seg = rng.uniform(-20, 20, (300, 2, 2))
    w = World([tuple(map(tuple, s)) for s in seg], cell=1.0)
    from dynamic_gap.sim.world import point_segment_distance

    for p, r in [((0, 0), 3.0), ((15, -12), 5.0), ((40, 40), 2.0), ((-19, 19), 0.5)]:
        d = point_segment_distance(np.array(p, float), w.starts, w.ends)
        assert set(w.segments_within(p, r).tolist()) == set(np.nonzero(d <= r)[0].tolist())


def write_map(tmp_path, rows, negate=0, image="tiny.pgm", origin=(-1.0, 2.0, 0.0), res=0.5, ascii_pgm=False):
    """rows: strings, '#' occupied (black), '.' free (white), '?' unknown (grey)."""
    h, w = len(rows), len(rows[0])
    grey = {"#": 0, ".": 254, "?": 205}
    pix = bytes(grey[c] for row in rows for c in row)
    if negate:
        pix = bytes(255 - p for p in pix)
    if ascii_pgm:
        body = f"P2\n# hand-made\n{w} {h}\n255\n" + " ".join(str(p) for p in pix) + "\n"
        (tmp_path / image).write_text(body)
    else:
        (tmp_path / image).write_bytes(f"P5\n# hand-made\n{w} {h}\n255\n".encode() + pix)
    (tmp_path / "map.yaml").write_text(
        f"image: {image}\nresolution: {res}\norigin: [{origin[0]}, {origin[1]}, {origin[2]}]\n"
        f"negate: {negate}\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
    )
    return tmp_path / "map.yaml"


def test_single_occupied_cell_gives_its_four_edges(tmp_path):
    # 3x3 image, the centre pixel occupied; resolution 0.5, origin (-1, 2):
    # the cell spans x in [-0.5, 0], y in [2.5, 3.0]
    world = load_map(write_map(tmp_path, ["...", ".#.", "..."]))
    expected = canon([((-0.5, 2.5), (0.0, 2.5)), ((-0.5, 3.0), (0.0, 3.0)),
                      ((-0.5, 2.5), (-0.5, 3.0)), ((0.0, 2.5), (0.0, 3.0))])
    assert canon_world(world) == expected


def test_rows_merge_into_runs_and_image_top_is_max_y(tmp_path):
    # top row fully occupied (4 cells): one rectangle 2 m x 0.5 m at y in [3.0, 3.5]
    world = load_map(write_map(tmp_path, ["####", "....", "...."]))
    expected = canon([((-1.0, 3.0), (1.0, 3.0)), ((-1.0, 3.5), (1.0, 3.5)),
                      ((-1.0, 3.0), (-1.0, 3.5)), ((1.0, 3.0), (1.0, 3.5))])
    assert canon_world(world) == expected


def test_l_shape_negate_ascii_and_unknown(tmp_path):
    rows = ["#.", "##"]  # L: cells (0,1),(0,0),(1,0) in grid x,y with y up
    for negate, ascii_pgm in [(0, False), (1, True)]:
        world = load_map(write_map(tmp_path, rows, negate=negate, origin=(0, 0, 0), res=1.0, ascii_pgm=ascii_pgm))
        expected = canon([((0, 0), (2, 0)), ((2, 0), (2, 1)), ((1, 1), (2, 1)), ((1, 1), (1, 2)),
                          ((0, 2), (1, 2)), ((0, 0), (0, 2))])
        assert canon_world(world) == expected
    world = load_map(write_map(tmp_path, ["?."], origin=(0, 0, 0), res=1.0))
    assert len(world) == 0
    world = load_map(write_map(tmp_path, ["?."], origin=(0, 0, 0), res=1.0), unknown_as_occupied=True)
    assert len(world) == 4


def test_png_map_and_ray_cast_into_it(tmp_path):
    import matplotlib.image as mpimg

    img = np.ones((20, 20))
    img[:, 15] = 0.0  # a wall column: x in [1.5, 1.6] with resolution 0.1, origin (0, 0)
    mpimg.imsave(tmp_path / "wall.png", img, cmap="gray", vmin=0, vmax=1)
    yaml = write_map(tmp_path, ["."], image="x.pgm")  # placeholder, overwritten below
    yaml.write_text("image: wall.png\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    world = load_map(yaml)
    assert len(world) == 4
    lidar = Lidar(4, -math.pi, math.pi / 2, 0.05, 5.0, 0.0)
    r = lidar.ranges((0.5, 1.0, 0.0), world)
    assert r[2] == pytest.approx(1.0)  # x = 1.5 from x = 0.5


def test_missing_yaml_key_is_named(tmp_path):
    (tmp_path / "bad.yaml").write_text("image: a.pgm\norigin: [0, 0, 0]\n")
    with pytest.raises(ValueError, match="resolution"):
        load_map(tmp_path / "bad.yaml")
