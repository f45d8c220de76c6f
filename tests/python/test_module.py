"""pushbelt.run, pushbelt.Scenario and the module's errors (docs/python.md).

Runs are short (a few ms of simulated time) on a belt with fewer ring layers and nodes, so the file
takes a few seconds: the answers checked hold for any belt (finite slip, the sample spacing, the
files of a run directory agreeing with what run() returns, an interrupted run ending cleanly).
"""
import json
import math
import os
import signal
import tempfile
import threading
import time
import unittest

import numpy as np

import pushbelt

# A cheaper belt: the block count stays (it follows the geometry), the rings get coarser.
SMALL = {'belt.rings.layers': 2, 'belt.rings.nodes_per_layer': 70}


def small(**more):
    o = dict(SMALL)
    o.update(more)
    return o


class ScenarioTest(unittest.TestCase):
    def test_reference_and_overrides(self):
        ref = pushbelt.Scenario()
        self.assertTrue(ref.source.startswith('<reference'), ref.source)
        self.assertIsNone(ref.file)
        s = pushbelt.Scenario(overrides={'simulation.end_time': 0.005, 'simulation.stop_at_steady_state': True,
                                         'belt.rings.layers': 3, 'belt.rings.node_placement': 'count'})
        self.assertEqual(s['simulation.end_time'], 0.005)
        self.assertIs(s['simulation.stop_at_steady_state'], True)
        self.assertEqual(s['belt.rings.layers'], 3)
        self.assertEqual(s['belt.rings.node_placement'], 'count')
        # A key in degrees reads back in degrees, as a file writes it.
        self.assertAlmostEqual(s['variator.wedge_angle_deg'], ref['variator.wedge_angle_deg'])
        self.assertIn('end_time: 0.005  # --set', s.yaml)
        # A Scenario extended by more overrides keeps its own first.
        t = pushbelt.Scenario(s, {'simulation.end_time': 0.002})
        self.assertEqual(t['simulation.end_time'], 0.002)
        self.assertEqual(t['belt.rings.layers'], 3)
        self.assertIn('simulation.end_time', ref.keys())

    def test_numpy_values(self):
        s = pushbelt.Scenario(overrides={'simulation.end_time': np.float64(0.004), 'belt.rings.layers': np.int64(3),
                                         'operation.ratio': 2 / 3})
        self.assertEqual(s['simulation.end_time'], 0.004)
        self.assertEqual(s['belt.rings.layers'], 3)
        self.assertEqual(s['operation.ratio'], 2 / 3)  # a float arrives exactly (its repr)

    def test_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, 'short.yaml')
            with open(path, 'w') as f:
                f.write('simulation:\n  end_time: 0.003\n')
            s = pushbelt.Scenario(path)
            self.assertEqual(s.file, path)
            self.assertEqual(s['simulation.end_time'], 0.003)

    def test_unknown_key(self):
        with self.assertRaises(ValueError) as e:
            pushbelt.Scenario(overrides={'simulation.end_tme': 1})
        self.assertIn('simulation.end_tme', str(e.exception))
        self.assertIn('unknown key', str(e.exception))
        self.assertIn('simulation.end_time', str(e.exception))  # the suggestion
        self.assertIsInstance(e.exception, pushbelt.InputError)
        self.assertEqual(e.exception.key, 'simulation.end_tme')

    def test_out_of_range(self):
        with self.assertRaises(ValueError) as e:
            pushbelt.run(overrides={'simulation.end_time': -1.0})
        msg = str(e.exception)
        self.assertIn('simulation.end_time', msg)
        self.assertIn('allowed', msg)
        with self.assertRaises(ValueError) as e:
            pushbelt.Simulation(overrides={'belt.rings.layers': 0})
        self.assertIn('belt.rings.layers', str(e.exception))
        self.assertIn('1 <= value <= 20', str(e.exception))

    def test_bad_values(self):
        with self.assertRaises(ValueError) as e:
            pushbelt.Scenario(overrides={'simulation.end_time': [1, 2]})
        self.assertIn('simulation.end_time', str(e.exception))
        with self.assertRaises(ValueError):
            pushbelt.Scenario(overrides={'simulation.end_time': 'soon'})
        with self.assertRaises(ValueError):
            pushbelt.Scenario(overrides={'simulation.end_time': float('nan')})
        with self.assertRaises(ValueError):
            pushbelt.Scenario(overrides=[('simulation.end_time', 1)])

    def test_missing_file(self):
        with self.assertRaises(FileNotFoundError) as e:
            pushbelt.run('/nonexistent/scenario.yaml')
        self.assertIn('/nonexistent/scenario.yaml', str(e.exception))
        self.assertIn('cannot read the scenario file', str(e.exception))


class RunTest(unittest.TestCase):
    def test_short_run(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, 'run')
            r = pushbelt.run(overrides=small(**{'simulation.end_time': 0.005}), out=out)
            interval = r.scenario['simulation.sample_interval']
            self.assertTrue(math.isfinite(r.summary['slip']))
            self.assertIn(r.status, ('end_time', 'steady'))
            self.assertEqual(r.summary['status'], r.status)
            t = r.series['time']
            self.assertEqual(len(t), r.samples)
            self.assertGreaterEqual(len(t), 40)
            self.assertTrue(np.all(np.diff(t) > 0))
            # One sample every simulation.sample_interval, rounded to whole steps of dt.
            dt = r.summary['dt']
            spacing = round(interval / dt) * dt
            np.testing.assert_allclose(np.diff(t), spacing, rtol=1e-6)
            self.assertLess(abs(spacing - interval), dt)
            self.assertAlmostEqual(t[-1], 0.005, delta=interval)
            # The energy book closes: what went in went out, was dissipated or is stored.
            # (relative to the input work, which is small while the torque ramps up: in joules a small part of the stored energy).
            self.assertLess(abs(r.summary['energy_balance_error']), 0.1)
            residual = r.series['energy_balance_error'] * r.series['input_work']
            self.assertLess(np.max(np.abs(residual)), 2e-3 * r.series['stored'][0])
            # The run directory holds what run() returned.
            with open(os.path.join(out, 'summary.json')) as f:
                self.assertEqual(json.load(f), r.summary)
            csv = np.genfromtxt(os.path.join(out, 'timeseries.csv'), delimiter=',', names=True)
            self.assertEqual(list(csv.dtype.names), list(r.series.keys()))
            for name in r.series:
                np.testing.assert_allclose(csv[name], r.series[name], rtol=1e-8, atol=1e-12, err_msg=name)
            with open(os.path.join(out, 'wrap.csv')) as f:
                header = f.readline().strip().split(',')
            self.assertEqual(header, list(r.distributions.keys()))
            self.assertIsInstance(r.distributions['segment'], list)
            self.assertEqual(len(r.distributions['segment']), len(r.distributions['bin']))
            self.assertEqual(r.distributions['compression'].dtype, np.float64)
            self.assertTrue(os.path.isfile(os.path.join(out, 'scenario.yaml')))
            # A second run of another scenario into the same folder is refused, as `pushbelt run --out` refuses it.
            with self.assertRaises(ValueError) as e:
                pushbelt.run(overrides=small(**{'simulation.end_time': 0.001}), out=out)
            self.assertIn('out', str(e.exception))

    def test_ctrl_c(self):
        """SIGINT during a run ends it after the current step: status interrupted, files written, KeyboardInterrupt."""
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, 'run')
            timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
            start = time.monotonic()
            timer.start()
            try:
                with self.assertRaises(KeyboardInterrupt) as e:
                    pushbelt.run(overrides=small(**{'simulation.end_time': 1.0}), out=out)
            finally:
                timer.cancel()
            self.assertLess(time.monotonic() - start, 20.0)
            r = e.exception.result
            self.assertEqual(r.status, 'interrupted')
            self.assertGreater(r.samples, 0)
            self.assertEqual(len(r.series['time']), r.samples)
            with open(os.path.join(out, 'summary.json')) as f:
                summary = json.load(f)
            self.assertEqual(summary['status'], 'interrupted')
            self.assertLess(summary['sim_time'], 1.0)
            self.assertTrue(os.path.isfile(os.path.join(out, 'checkpoint.bin')))


if __name__ == '__main__':
    unittest.main()
