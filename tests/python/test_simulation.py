"""pushbelt.Simulation: stepping from Python, state arrays that alias the simulator's memory.

The checks are physical or structural, not replays: the views change in place when the state
steps; their base keeps the memory alive after `del sim`; the positions advance by the velocities
times the time step (the views are the state, and dt is the step taken); quaternions are unit ones
in the documented (x, y, z, w) order; the energy book of measure() closes.
"""
import gc
import os
import signal
import threading
import unittest
import weakref

import numpy as np

import pushbelt

SMALL = {'belt.rings.layers': 2, 'belt.rings.nodes_per_layer': 70}


class SimulationTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.sim = pushbelt.Simulation(overrides=SMALL)

    def test_shapes(self):
        s = self.sim
        n = s.block_count
        self.assertGreater(n, 100)
        self.assertEqual(s.ring_layers, 4)  # two packs of two layers
        self.assertEqual(s.ring_nodes, 70)
        self.assertEqual(s.block_positions.shape, (n, 3))
        self.assertEqual(s.block_velocities.shape, (n, 3))
        self.assertEqual(s.block_angular_velocities.shape, (n, 3))
        self.assertEqual(s.block_quaternions.shape, (n, 4))
        self.assertEqual(s.ring_positions.shape, (4, 70, 3))
        self.assertEqual(s.ring_velocities.shape, (4, 70, 3))
        self.assertEqual(s.block_positions.dtype, np.float64)
        self.assertGreater(s.dt, 0)
        self.assertLess(s.dt, 1e-4)
        # Unit quaternions.
        np.testing.assert_allclose(np.linalg.norm(s.block_quaternions, axis=1), 1.0, atol=1e-9)
        # The belt runs about two pulley axes: blocks spread over a loop some 0.1 m across, not at the origin.
        span = s.block_positions.max(axis=0) - s.block_positions.min(axis=0)
        self.assertGreater(span[:2].max(), 0.1)

    def test_views_alias_state(self):
        s = pushbelt.Simulation(overrides=SMALL)
        p = s.block_positions
        q = s.block_quaternions
        r = s.ring_positions
        p0, q0, r0 = p.copy(), q.copy(), r.copy()
        self.assertTrue(np.shares_memory(p, s.block_positions))
        self.assertFalse(p.flags.writeable)
        with self.assertRaises(ValueError):
            p[0, 0] = 1.0
        t0 = s.time
        s.step(20)
        self.assertEqual(s.steps, 20)
        self.assertAlmostEqual(s.time - t0, 20 * s.dt, delta=1e-12)
        # The old views show the new state.
        self.assertGreater(np.abs(p - p0).max(), 0)
        self.assertGreater(np.abs(q - q0).max(), 0)
        self.assertGreater(np.abs(r - r0).max(), 0)
        np.testing.assert_array_equal(p, s.block_positions)

    def test_base_keeps_memory_alive(self):
        s = pushbelt.Simulation(overrides=SMALL)
        alive = weakref.ref(s)
        p = s.block_positions
        v = s.ring_velocities
        expected = p.copy()
        del s
        gc.collect()
        self.assertIsNotNone(alive(), 'a view must keep its Simulation alive')
        np.testing.assert_array_equal(p, expected)
        self.assertTrue(np.all(np.isfinite(v)))
        del p, v
        gc.collect()
        self.assertIsNone(alive(), 'the Simulation goes with its last view')

    def test_positions_follow_velocities(self):
        """x(t + h) - x(t) = h (v(t) + v(t + h)) / 2 up to the curvature of the path: the views are the state."""
        s = self.sim
        s.step(50)  # past the first contact transients
        x0, v0 = s.block_positions.copy(), s.block_velocities.copy()
        n = 10
        s.step(n)
        x1, v1 = s.block_positions.copy(), s.block_velocities.copy()
        h = n * s.dt
        moved = (x1 - x0) / h
        mean_v = 0.5 * (v0 + v1)
        speed = np.linalg.norm(mean_v, axis=1)
        self.assertGreater(np.median(speed), 1.0)  # the belt runs at metres per second
        err = np.linalg.norm(moved - mean_v, axis=1)
        self.assertLess(np.median(err / speed), 1e-2)
        # Ring nodes too.
        r0 = s.ring_positions.copy()
        w0 = s.ring_velocities.copy()
        s.step(n)
        r1 = s.ring_positions.copy()
        w1 = s.ring_velocities.copy()
        err = np.linalg.norm((r1 - r0) / h - 0.5 * (w0 + w1), axis=2)
        # (the nodes vibrate at a higher frequency than the blocks: a looser bound)
        self.assertLess(np.median(err / np.linalg.norm(w1, axis=2)), 5e-2)

    def test_quaternion_order(self):
        """Eigen's (x, y, z, w): the world angular velocity R(q) omega_body of a block on a wrap is about the shafts' axis, z."""
        s = self.sim

        def rotations(x, y, z, w):
            return np.stack([
                np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=1),
                np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], axis=1),
                np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=1)], axis=1)

        q = s.block_quaternions
        wb = s.block_angular_velocities
        turning = np.linalg.norm(wb, axis=1) > 0.5 * np.linalg.norm(wb, axis=1).max()
        self.assertGreater(turning.sum(), 50)  # the blocks on the two wraps

        def alignment(R):
            ww = np.einsum('nij,nj->ni', R, wb)[turning]
            return np.median(np.abs(ww[:, 2]) / np.linalg.norm(ww, axis=1))

        self.assertGreater(alignment(rotations(q[:, 0], q[:, 1], q[:, 2], q[:, 3])), 0.99)
        # Read as (w, x, y, z) the same quaternions turn the blocks elsewhere: the order matters.
        self.assertLess(alignment(rotations(q[:, 1], q[:, 2], q[:, 3], q[:, 0])), 0.99)

    def test_measure(self):
        s = self.sim
        s.step(100)
        m = s.measure()
        self.assertAlmostEqual(m['time'], s.time, delta=1e-15)
        # The energy book closes: input - output - dissipated - (stored - stored at assembly), the residual
        # energy_balance_error is relative to the input work (small this early), is a small part of the energy stored.
        residual = m['energy_balance_error'] * m['input_work']
        self.assertLess(abs(residual), 2e-3 * m['stored'])
        self.assertGreater(m['stored'], 0)
        self.assertGreater(m['omega_p'], 0)
        for k in ('Tp', 'Ts', 'Fp', 'Fs', 'slip', 'psi', 'stored', 'input_work'):
            self.assertTrue(np.isfinite(m[k]), k)

    def test_ctrl_c_stops_stepping(self):
        s = pushbelt.Simulation(overrides=SMALL)
        timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
        timer.start()
        try:
            with self.assertRaises(KeyboardInterrupt):
                s.step(10 ** 8)  # hours of stepping without the signal
        finally:
            timer.cancel()
        # Stopped between two steps: the state is whole and steps on.
        self.assertGreater(s.steps, 0)
        self.assertLess(s.steps, 10 ** 8)
        self.assertAlmostEqual(s.time, s.steps * s.dt, delta=1e-9)
        self.assertTrue(np.all(np.isfinite(s.block_positions)))
        s.step(1)

    def test_bad_step(self):
        with self.assertRaises(ValueError) as e:
            self.sim.step(-1)
        self.assertIn('n', str(e.exception))


if __name__ == '__main__':
    unittest.main()
