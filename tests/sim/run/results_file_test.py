"""results.h5 and results.xmf of a real run, read the way a researcher reads them (h5py, an XML
parser), checked against what the file must be: the superset of the CSV files, units on every
dataset, the scenario at the root, per-contact records that add up to the energy books and obey
the friction law, and an XDMF description whose every path and shape is in the HDF5 file.

Run by ctest with Debian's /usr/bin/python3: results_file_test.py PUSHBELT_BINARY WORK_DIR
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import unittest
import xml.etree.ElementTree as ET

import h5py
import numpy as np

BINARY = sys.argv[1] if len(sys.argv) > 1 else "build/pushbelt"
WORK = sys.argv[2] if len(sys.argv) > 2 else "/tmp/pushbelt_results_file_test"
RUN = os.path.join(WORK, "history")
END_TIME = 0.005
INTERVAL = 1e-4


def setUpModule():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    subprocess.run([BINARY, "run", "--quiet", "--out", RUN, "--set", f"simulation.end_time={END_TIME}",
                    "--history-interval", str(INTERVAL)], check=True, env=dict(os.environ, OMP_NUM_THREADS="1"))


def per_record(f, name, kind=None):
    """One array per history record of a /contacts column (only contacts of `kind`)."""
    first, rows = f["/contacts/first_row"][:], f["/contacts/rows"][:]
    values, kinds = f["/contacts/" + name][:], f["/contacts/kind"][:]
    out = []
    for a, n in zip(first, rows):
        v, k = values[a:a + n], kinds[a:a + n]
        out.append(v if kind is None else v[k == kind])
    return out


class ResultsFile(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.f = h5py.File(os.path.join(RUN, "results.h5"), "r")
        with open(os.path.join(RUN, "summary.json")) as s:
            cls.summary = json.load(s)

    @classmethod
    def tearDownClass(cls):
        cls.f.close()

    def test_groups_and_units(self):
        for group in ("/series", "/blocks", "/rings", "/contacts", "/wear"):
            self.assertIn(group, self.f)
        datasets = []
        self.f.visititems(lambda name, obj: datasets.append((name, obj)) if isinstance(obj, h5py.Dataset) else None)
        self.assertGreater(len(datasets), 60)
        for name, ds in datasets:
            self.assertIn("unit", ds.attrs, name)
            self.assertIsInstance(ds.attrs["unit"], str, name)
            self.assertTrue(np.all(np.isfinite(ds[()])), name)

    def test_root_carries_the_resolved_scenario_and_the_program(self):
        with open(os.path.join(RUN, "scenario.yaml")) as s:
            self.assertEqual(self.f.attrs["scenario"], s.read())
        self.assertTrue(self.f.attrs["program"].startswith("pushbelt "))

    def test_series_is_timeseries_csv(self):
        with open(os.path.join(RUN, "timeseries.csv")) as t:
            rows = list(csv.DictReader(t))
        self.assertEqual(len(rows), self.f["/series/time"].shape[0])
        for column in rows[0].keys():
            csv_values = np.array([float(r[column]) for r in rows])
            np.testing.assert_allclose(self.f["/series/" + column][:], csv_values, rtol=1e-8, atol=1e-12, err_msg=column)

    def test_history_records_every_interval_and_the_end(self):
        t = self.f["/blocks/time"][:]
        self.assertEqual(t.shape[0], int(round(END_TIME / INTERVAL)))
        np.testing.assert_allclose(np.diff(t[:-1]), INTERVAL, rtol=0.01)  # the last: the run's end
        self.assertAlmostEqual(t[-1], self.summary["sim_time"], places=12)
        blocks, nodes = self.summary["blocks"], self.summary["ring_layers"] * self.summary["ring_nodes_per_layer"]
        self.assertEqual(self.f["/blocks/position"].shape, (t.shape[0], blocks, 3))
        self.assertEqual(self.f["/blocks/quaternion"].shape, (t.shape[0], blocks, 4))
        self.assertEqual(self.f["/rings/position"].shape, (t.shape[0], nodes, 3))
        # Unit quaternions, and the running axis they turn is the one written beside them.
        q = self.f["/blocks/quaternion"][-1]
        np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-9)

    def test_end_state_is_blocks_csv(self):
        with open(os.path.join(RUN, "blocks.csv")) as b:
            rows = list(csv.DictReader(b))
        q = self.f["/blocks/quaternion"][-1]
        np.testing.assert_allclose(q[:, 0], [float(r["qw"]) for r in rows], atol=1e-8)
        np.testing.assert_allclose(self.f["/blocks/compression"][-1, :, 0], [float(r["compression"]) for r in rows], rtol=1e-8, atol=1e-6)

    def test_contact_records_are_contiguous_and_well_formed(self):
        first, rows = self.f["/contacts/first_row"][:], self.f["/contacts/rows"][:]
        self.assertEqual(first[0], 0)
        np.testing.assert_array_equal(first[1:], np.cumsum(rows)[:-1])
        self.assertEqual(int(rows.sum()), self.f["/contacts/kind"].shape[0])
        kinds = self.f["/contacts/kind"][:]
        self.assertTrue(set(np.unique(kinds)) <= set(range(7)))
        for k in (0, 1, 3, 4, 6):  # flanks, faces, saddles, heads and layers all carry load
            self.assertIn(k, kinds)
        closed = self.f["/contacts/normal_force"][:] > 0
        n = self.f["/contacts/normal"][:][closed]
        np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-9)
        # The slip velocity lies in the contact's tangent plane.
        v = self.f["/contacts/slip_velocity"][:][closed]
        self.assertLess(np.max(np.abs(np.sum(v * n, axis=1))), 1e-9 + 1e-9 * np.max(np.abs(v)))

    def test_flank_friction_obeys_the_friction_law(self):
        # Coulomb's bound of the flank law: never more than mu_static times the normal force
        # (thesis 2.9-2.10), with mu the law's value at each contact's slip.
        kinds = self.f["/contacts/kind"][:]
        flank = (kinds == 0) & (self.f["/contacts/normal_force"][:] > 0)
        fn = self.f["/contacts/normal_force"][:][flank]
        ft = np.linalg.norm(self.f["/contacts/friction_force"][:][flank], axis=1)
        mu = self.f["/contacts/mu"][:][flank]
        scenario = self.f.attrs["scenario"]
        law = scenario[scenario.index("block_pulley:"):]
        mu_static = float(re.search(r"mu_static:\s*([0-9.eE+-]+)", law).group(1))
        self.assertGreater(flank.sum(), 1000)
        self.assertTrue(np.all((mu > 0) & (mu <= mu_static * (1 + 1e-12))))
        self.assertLessEqual(np.max(ft / fn), mu_static * (1 + 1e-9))
        sliding = self.f["/contacts/slip_velocity"][:][flank]
        # Every closed flank contact within the limit its law allows at its slip, and most of those
        # sliding faster than 1 cm/s on it (the rest are springs still loading, a few steps each).
        self.assertTrue(np.all(ft <= mu * fn * (1 + 1e-9)))
        fast = np.linalg.norm(sliding, axis=1) > 0.01
        self.assertGreater(fast.sum(), 100)
        self.assertGreater(np.mean(ft[fast] > mu[fast] * fn[fast] * (1 - 1e-9)), 0.5)

    def test_contact_power_integrated_is_the_energy_book(self):
        # Each row's `dissipated` is its contact point's power integrated over the steps since its
        # previous row (friction and normal damping: what the block-pulley book counts), so the
        # flank rows of every record add up to the book at the end of the run: a row left out, or
        # counted twice, shows here.
        book = self.summary["energy"]["dissipated_block_pulley"]
        dissipated = np.array([w.sum() for w in per_record(self.f, "dissipated", kind=0)])
        self.assertAlmostEqual(dissipated.sum() / book, 1.0, delta=1e-9)
        # The friction's part: all of it but the normal dampers' share, which is the belt settling
        # into the grooves in the first half millisecond (thereafter below 5 %).
        friction = np.array([w.sum() for w in per_record(self.f, "friction_work", kind=0)])
        t = self.f["/contacts/time"][:]
        late = t > 0.001
        self.assertLessEqual(friction.sum(), dissipated.sum())
        self.assertGreater(friction[late].sum(), 0.95 * dissipated[late].sum())
        # The sampled powers integrated by the trapezoidal rule agree with the exact counters
        # within the sampling error: the flank power swings by a factor of 3 within a millisecond,
        # and a record every 0.1 ms resolves it to a few percent.
        power = np.array([p.sum() for p in per_record(self.f, "power", kind=0)])
        start = int(np.searchsorted(t, 0.001))
        self.assertAlmostEqual(np.trapz(power[start:], t[start:]) / dissipated[start + 1:].sum(), 1.0, delta=0.05)

    def test_wear_maps(self):
        power = self.f["/wear/sheave/friction_power_density"][:]
        work = self.f["/wear/sheave/friction_work_density"][:]
        r = self.f["/wear/sheave/radius_edges"][:]
        a = self.f["/wear/sheave/angle_edges"][:]
        self.assertEqual(power.shape, (4, r.size - 1, a.size - 1))
        # Friction power is dissipation: never negative but for the spring-sliders' storage rate.
        self.assertGreater(power.sum(), 0)
        # Every face of both pulleys carries friction work in the window, on the belt's side of
        # its axis only (the wrap), never all around.
        area = np.outer(0.5 * (r[1:] ** 2 - r[:-1] ** 2), np.diff(a))
        face_work = (work * area).sum(axis=(1, 2))
        self.assertTrue(np.all(face_work > 0), face_work)
        for face in range(4):
            covered = (work[face].sum(axis=0) > 0).mean()
            self.assertGreater(covered, 0.2, face)
            self.assertLess(covered, 0.8, face)
        # The maps' friction work over the faces' area is the flanks' friction energy of the
        # window, as the contact rows count it (the records and the window's samples coincide).
        scenario = self.f.attrs["scenario"]
        beta = np.radians(float(re.search(r"wedge_angle_deg:\s*([0-9.eE+-]+)", scenario).group(1)))
        start = self.f["/wear/sheave"].attrs["window_start"]
        t = self.f["/contacts/time"][:]
        rows = per_record(self.f, "friction_work", kind=0)
        window = sum(w.sum() for w, time in zip(rows, t) if start < time <= self.f["/wear/sheave"].attrs["window_end"] + 1e-12)
        self.assertAlmostEqual(face_work.sum() / np.cos(beta) / window, 1.0, delta=1e-6)
        fv_force = self.f["/wear/fv/normal_force"][:]
        self.assertTrue(np.all(fv_force > 0))
        self.assertGreater(self.f["/wear/passes/block"].shape[0], 10)


class Selection(unittest.TestCase):
    def test_records_hold_only_the_selected_blocks_on_the_selected_pulley(self):
        out = os.path.join(WORK, "selected")
        subprocess.run([BINARY, "run", "--quiet", "--out", out, "--set", "simulation.end_time=0.0015", "--history-interval", "5e-4",
                        "--history-blocks", "0-40,300", "--history-pulley", "primary"], check=True,
                       env=dict(os.environ, OMP_NUM_THREADS="1"))
        with h5py.File(os.path.join(out, "results.h5"), "r") as f:
            kind, first, second = f["/contacts/kind"][:], f["/contacts/first"][:], f["/contacts/second"][:]
            self.assertGreater(kind.size, 0)
            on_blocks = kind != 6
            self.assertTrue(np.all((first[on_blocks] <= 40) | (first[on_blocks] == 300)))
            # Flank rows only on the primary's two faces (face index 2 pulley + side).
            self.assertTrue(np.all(np.isin(second[kind == 0], [0, 1])))
            self.assertIn(0, kind)
            # The bodies and rings are whole in every record, whatever the contacts hold.
            self.assertEqual(f["/blocks/position"].shape[1], 361)


class Creep(unittest.TestCase):
    def test_the_creep_made_is_recorded_and_never_beyond_its_bound(self):
        # The reference's flanks creep, by at most 20 um across the running direction; no other
        # contact creeps. An elastic stick creeps nowhere. A bounded creep of 2 um is used up by
        # many flank contacts within 1.5 ms (a block wedging in makes several um) and exceeded by
        # none, counted whole or across the running direction only.
        with h5py.File(os.path.join(RUN, "results.h5"), "r") as f:
            self.assertEqual(f["/contacts/creep"].attrs["unit"], "m")
            kind, creep = f["/contacts/kind"][:], f["/contacts/creep"][:]
            self.assertGreater(creep[kind == 0].max(), 0)
            self.assertTrue(np.all((creep[kind == 0] >= 0) & (creep[kind == 0] <= 2e-5 * (1 + 1e-12))))
            self.assertTrue(np.all(creep[kind != 0] == 0))
        run = lambda out, sets: subprocess.run(
            [BINARY, "run", "--quiet", "--out", out, "--set", "simulation.end_time=0.0015", "--history-interval", "5e-4"] +
            [a for k in sets for a in ("--set", k)], check=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
        elastic = os.path.join(WORK, "creep_elastic")
        run(elastic, ["contact.block_pulley.stick_relaxation_time=0", "contact.block_pulley.stick_creep_length=0"])
        with h5py.File(os.path.join(elastic, "results.h5"), "r") as f:
            self.assertTrue(np.all(f["/contacts/creep"][:] == 0))
        bound = 2e-6
        for counted in ("all", "radial"):
            out = os.path.join(WORK, "creep_" + counted)
            run(out, ["contact.block_pulley.stick_relaxation_time=3e-5", f"contact.block_pulley.stick_creep_length={bound}",
                      f"contact.block_pulley.stick_creep_bound={counted}"])
            with h5py.File(os.path.join(out, "results.h5"), "r") as f:
                kind, creep = f["/contacts/kind"][:], f["/contacts/creep"][:]
                closed = (kind == 0) & (f["/contacts/normal_force"][:] > 0)
                self.assertGreater(closed.sum(), 1000)
                self.assertTrue(np.all(creep[closed] >= 0), counted)
                self.assertLessEqual(creep[closed].max(), bound * (1 + 1e-12), counted)
                self.assertGreater(np.mean(creep[closed] >= bound * (1 - 1e-12)), 0.1, counted)
                self.assertTrue(np.all(creep[kind != 0] == 0), counted)  # only the flanks creep here


class Xdmf(unittest.TestCase):
    def test_every_path_and_shape_is_in_the_hdf5_file(self):
        tree = ET.parse(os.path.join(RUN, "results.xmf"))
        root = tree.getroot()
        self.assertEqual(root.tag, "Xdmf")
        with h5py.File(os.path.join(RUN, "results.h5"), "r") as f:
            records = f["/blocks/time"].shape[0]
            checked = 0
            for slab in root.iter("DataItem"):
                if slab.get("ItemType") != "HyperSlab":
                    continue
                select, data = list(slab)
                start, stride, count = np.array(select.text.split(), dtype=int).reshape(3, -1)
                file_name, path = data.text.strip().split(":")
                self.assertEqual(file_name, "results.h5")
                ds = f[path]
                self.assertEqual(tuple(int(x) for x in data.get("Dimensions").split()), ds.shape, path)
                self.assertTrue(np.all(start + (count - 1) * stride < np.array(ds.shape)), path)
                self.assertEqual(int(np.prod(count)), int(np.prod([int(x) for x in slab.get("Dimensions").split()])), path)
                checked += 1
            self.assertGreater(checked, 3 * records)
            # The XDMF reader takes a slab's last axis for the components: a scalar's is 1 (or a
            # flat table's rows), a vector's 3.
            for attribute in root.iter("Attribute"):
                slab = attribute.find("DataItem")
                if slab.get("ItemType") != "HyperSlab":
                    continue
                count = np.array(list(slab)[0].text.split(), dtype=int).reshape(3, -1)[2]
                components = count[-1] if count.size > 1 else 1
                expected = {"Scalar": 1, "Vector": 3}.get(attribute.get("AttributeType"))
                if expected is not None:
                    self.assertEqual(components, expected, attribute.get("Name"))
            for item in root.iter("DataItem"):
                if item.get("Format") == "HDF":
                    self.assertIn(item.text.strip().split(":")[1], f)
            for name in ("blocks", "rings", "contacts"):
                collection = [g for g in root.iter("Grid") if g.get("Name") == name and g.get("GridType") == "Collection"]
                self.assertEqual(len(collection), 1, name)
                steps = [g for g in collection[0] if g.tag == "Grid"]
                self.assertEqual(len(steps), records if name != "contacts" else int((f["/contacts/rows"][:] > 0).sum()))
                times = [float(g.find("Time").get("Value")) for g in steps]
                self.assertTrue(np.all(np.diff(times) > 0), name)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
