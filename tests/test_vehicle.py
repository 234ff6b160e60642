"""vehicle.toml: the shipped FTB1 description and the errors for a bad one."""

from __future__ import annotations

import numpy as np
import pytest

from aerosim.errors import VehicleError
from aerosim.vehicle import Vehicle

from conftest import FTB1


def test_ftb1_loads():
    v = Vehicle.load(FTB1)
    assert v.name == "ftb1" and v.mass_kg == 1250.0
    assert v.surface("elevon_left").max_rad == pytest.approx(np.radians(25))
    controls = v.pseudo_controls({"elevon_left": 0.1, "elevon_right": 0.3, "rudder": -0.05})
    assert controls["de"] == pytest.approx(0.2) and controls["da"] == pytest.approx(0.1)
    assert controls["dr"] == pytest.approx(-0.05)
    # structural (x aft, z up) -> body (x fwd, z down) offset from the CG
    np.testing.assert_allclose(v.to_body(v.cg_m + np.array([1.0, 0.5, 0.2])), [-1.0, 0.5, -0.2])
    assert v.inertia_kg_m2[0, 2] == -v.ixz_kg_m2
    assert {s.name for s in v.sensors} == {"imu", "air_data", "gps", "surfaces"}


def _write(tmp_path, text):
    path = tmp_path / "vehicle.toml"
    path.write_text(text)
    return path


def test_errors_name_the_field(tmp_path):
    good = (FTB1 / "vehicle.toml").read_text()
    with pytest.raises(VehicleError, match=r"vehicle.toml: field mass\.mass_kg missing"):
        Vehicle.load(_write(tmp_path, good.replace("mass_kg = 1250.0", "")))
    with pytest.raises(VehicleError, match=r"reference\.area_m2 must be > 0"):
        Vehicle.load(_write(tmp_path, good.replace("area_m2 = 3.6", "area_m2 = 0.0")))
    with pytest.raises(VehicleError, match=r"controls\.de\.elevon_middle: no such surface"):
        Vehicle.load(_write(tmp_path, good.replace("elevon_left = 0.5\nelevon_right = 0.5",
                                                   "elevon_middle = 1.0", 1)))
    with pytest.raises(VehicleError, match=r"mass\.cg_m must be 3 finite numbers"):
        Vehicle.load(_write(tmp_path, good.replace("cg_m = [5.0, 0.0, 0.0]", "cg_m = [5.0, 0.0]")))
    with pytest.raises(VehicleError, match="not valid TOML"):
        Vehicle.load(_write(tmp_path, good + "\n[[[broken"))
    with pytest.raises(VehicleError, match=r"surfaces\[0\] \(elevon_left\): min_deg must be < max_deg"):
        Vehicle.load(_write(tmp_path, good.replace("min_deg = -25.0", "min_deg = 30.0", 1)))
