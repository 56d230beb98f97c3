"""What ``design --aircraft`` prints is what the shipped map says (no flight)."""

import json

import pytest

from tracker.batch.design_map import Grid, axis_boundary, parse_grid, snap_rates
from tracker.batch.design_map_shipped import shipped_lines, shipped_path
from tracker.errors import UserError


@pytest.mark.parametrize("aircraft", ["aerosonde", "J3Cub"])
def test_the_printed_factors_are_the_shipped_maps(aircraft):
    path = shipped_path(aircraft)
    if not path.is_file():
        pytest.skip(f"no map shipped for {aircraft}")
    maps = json.loads(path.read_text())["maps"]
    text = "\n".join(shipped_lines(aircraft))
    for d in maps:
        for k in ("kx", "ky"):
            if d["conservatism"].get(k):
                least = "at least " if d["measured"][f"{k}_factor"]["grid_end"] else ""
                assert f"up to {least}{d['conservatism'][k]:.2g}x" in text


def test_an_airframe_without_a_map_says_so():
    assert "no measured map" in shipped_lines("aerosonde_elevon")[0]


def test_grids_parse_and_refuse():
    assert parse_grid("0.2:4:12", "--kx").values()[0] == pytest.approx(0.2)
    assert parse_grid("0.2:4:12", "--kx").values()[-1] == pytest.approx(4.0)
    for bad in ("4:1:3", "0:1:3", "a:b:c", "1:2:0", "1:2"):
        with pytest.raises(UserError, match="--kx"):
            parse_grid(bad, "--kx")


def test_rates_are_whole_numbers_of_aircraft_steps():
    rates = snap_rates(Grid(0.5, 10.0, 10), 20.0)
    assert all(abs(20.0 / f - round(20.0 / f)) < 1e-9 for f in rates)
    assert rates == sorted(set(rates))


def test_the_boundary_walks_from_the_first_converged_cell():
    f = [1.0, 2.0, 4.0, 8.0]
    assert axis_boundary(f, [False, True, True, False]) == (pytest.approx(32**0.5), "between")
    assert axis_boundary(f, [True, True, True, True]) == (8.0, "above")
    assert axis_boundary(f, [False] * 4)[1] == "none"
    assert axis_boundary(f, [False, True, True, True], upward=False) == (
        pytest.approx(2**0.5),
        "between",
    )
