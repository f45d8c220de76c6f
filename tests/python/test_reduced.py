"""pushbelt.psi, distribution, traction and shift: the reduced models from Python.

Physics first (Psi = 1 at rg 1 without torque, by the symmetry of the two pulleys; Psi = Fp/Fs; the
slip grows with the torque; a shift law is at rest where Fp/Fs = Psi), then the binding against the
command line: the same arguments to `pushbelt reduced ...` print the same numbers.
"""
import csv
import io
import os
import subprocess
import unittest

import numpy as np

import pushbelt

HERE = os.path.dirname(os.path.abspath(__file__))
BINARY = os.environ.get('PUSHBELT_BINARY', os.path.join(HERE, '..', '..', 'build', 'pushbelt'))


def cli(*args):
    """The CSV `pushbelt reduced ...` prints, as a dict of columns (numbers where they parse)."""
    text = subprocess.run([BINARY, 'reduced', *args], check=True, capture_output=True, text=True).stdout
    rows = list(csv.reader(io.StringIO(text)))
    out = {}
    for i, name in enumerate(rows[0]):
        cells = [r[i] for r in rows[1:]]
        try:
            out[name] = np.array([float(c) for c in cells])
        except ValueError:
            out[name] = cells
    return out


class PsiTest(unittest.TestCase):
    def test_symmetry_at_ratio_one(self):
        for model in ('pushbelt', 'continuous'):
            r = pushbelt.psi(model=model, ratio=1.0, tau_min=-0.5, tau_max=0.5, points=3)
            self.assertEqual(r['tau'].shape, (3,))
            self.assertAlmostEqual(r['tau'][1], 0.0)
            self.assertAlmostEqual(r['psi'][1], 1.0, delta=1e-6, msg=model)
            np.testing.assert_allclose(r['psi'], r['Fp'] / r['Fs'], rtol=1e-12)
            self.assertAlmostEqual(r['Tp'][1], 0.0, delta=1e-6 * abs(r['Tp'][2]))

    def test_against_command_line(self):
        r = pushbelt.psi(ratio=1.5, tau_min=-0.5, tau_max=0.8, points=6)
        c = cli('psi', '--ratio', '1.5', '--tau-min', '-0.5', '--tau-max', '0.8', '--points', '6')
        for k in ('tau', 'psi', 'Fp', 'Fs', 'Tp', 'T0'):
            np.testing.assert_allclose(r[k], c[k], rtol=1e-8, atol=1e-9, err_msg=k)
        self.assertEqual(r['regime'], c['regime'])
        # Overrides act as --set does.
        r = pushbelt.psi(overrides={'operation.secondary_clamping_force': 15000}, model='continuous', ratio=0.8,
                         tau_min=0, tau_max=0.9, points=4)
        c = cli('psi', '--set', 'operation.secondary_clamping_force=15000', '--model', 'continuous', '--ratio', '0.8',
                '--tau-min', '0', '--tau-max', '0.9', '--points', '4')
        np.testing.assert_allclose(r['psi'], c['psi'], rtol=1e-8)
        np.testing.assert_allclose(r['Fs'], 15000, rtol=1e-9)

    def test_errors(self):
        with self.assertRaises(ValueError) as e:
            pushbelt.psi(ratio=50)
        self.assertIn('ratio', str(e.exception))
        self.assertIn('allowed', str(e.exception))
        with self.assertRaises(ValueError) as e:
            pushbelt.psi(model='rubber')
        self.assertIn('model', str(e.exception))
        with self.assertRaises(ValueError) as e:
            pushbelt.psi(model='continuous', mu1=0.1)
        self.assertIn('mu1', str(e.exception))
        with self.assertRaises(ValueError) as e:
            pushbelt.psi(points=1)
        self.assertIn('points', str(e.exception))
        with self.assertRaises(ValueError) as e:
            pushbelt.psi(overrides={'friction.nope': 1})
        self.assertIn('friction.nope', str(e.exception))


class DistributionTest(unittest.TestCase):
    def test_balance_and_command_line(self):
        r = pushbelt.distribution(ratio=1.0, tau=0.5)
        self.assertAlmostEqual(r['psi'], r['Fp'] / r['Fs'], places=12)
        for pulley in ('primary', 'secondary'):
            a = r[pulley]
            self.assertTrue(np.all(np.diff(a['theta']) >= 0))
            self.assertLessEqual(a['theta'][-1], a['wrap'] + 1e-12)
            # q_N = n / R (normal force per unit length from the one per radian).
            np.testing.assert_allclose(a['qN'], a['dFn_dtheta'] / a['radius'], rtol=1e-12)
            self.assertTrue(np.all(a['S'] >= 0))
        c = cli('distribution', '--ratio', '1', '--tau', '0.5')
        prim = np.array([p == 'primary' for p in c['pulley']])
        for k in ('theta', 'S', 'Q', 'qN', 'dFn_dtheta', 'dP_dtheta'):
            np.testing.assert_allclose(r['primary'][k], c[k][prim], rtol=1e-8, atol=1e-6, err_msg=k)
            np.testing.assert_allclose(r['secondary'][k], c[k][~prim], rtol=1e-8, atol=1e-6, err_msg=k)

    def test_bad_tau(self):
        with self.assertRaises(ValueError) as e:
            pushbelt.distribution(tau=2)
        self.assertIn('tau', str(e.exception))


class TractionTest(unittest.TestCase):
    def test_slip_grows_with_torque(self):
        r = pushbelt.traction(ratio=1.0, tau_min=0, tau_max=0.8, points=9)
        self.assertAlmostEqual(r['nu_zero_load'][0], 0.0, places=12)
        self.assertTrue(np.all(np.diff(r['mu_eff']) > 0))
        self.assertTrue(np.all(np.diff(r['nu_zero_load']) >= 0))
        c = cli('traction', '--ratio', '1', '--tau-min', '0', '--tau-max', '0.8', '--points', '9')
        for k in ('tau', 'nu', 'nu_zero_load', 'mu_eff', 'Tp', 'Fp', 'Fs', 'gap_arc', 'belt_lengthening'):
            np.testing.assert_allclose(r[k], c[k], rtol=1e-8, atol=1e-12, err_msg=k)


class ShiftTest(unittest.TestCase):
    def test_rest_at_clamping_balance(self):
        r = pushbelt.shift(ratio=1.0, fp_fs_min=0.5, fp_fs_max=1.5, points=41)
        psi = r['psi']
        self.assertEqual(set(r['drg_dt']), {'ide', 'shafai', 'cmm'})
        for law, rate in r['drg_dt'].items():
            self.assertEqual(rate.shape, (41,))
            # d(rg)/dt changes sign once, where Fp/Fs passes Psi.
            sign = np.sign(rate)
            changes = np.nonzero(np.diff(sign) != 0)[0]
            self.assertGreaterEqual(len(changes), 1, law)
            i = changes[0]
            x0, x1, y0, y1 = r['fp_fs'][i], r['fp_fs'][i + 1], rate[i], rate[i + 1]
            zero = x0 - y0 * (x1 - x0) / (y1 - y0) if y1 != y0 else x0
            self.assertAlmostEqual(zero, psi, delta=0.03, msg=law)
        c = cli('shift', '--ratio', '1', '--fp-fs-min', '0.5', '--fp-fs-max', '1.5', '--points', '41')
        for law, rate in r['drg_dt'].items():
            rows = np.array([l == law for l in c['law']])
            np.testing.assert_allclose(rate, c['drg_dt'][rows], rtol=1e-8, atol=1e-12, err_msg=law)
            np.testing.assert_allclose(r['fp_fs'], c['fp_fs'][rows], rtol=1e-12)
            np.testing.assert_allclose(psi, c['psi'][rows], rtol=1e-8)

    def test_transient(self):
        psi = pushbelt.shift(ratio=1.0)['psi']
        # More primary clamping than the balance Fp/Fs = Psi needs shifts towards overdrive (rg grows), less towards low.
        up = pushbelt.shift(law='ide', transient=True, fp_fs=psi + 0.2, duration=0.2, dt=1e-3, every=10)
        self.assertEqual(set(up), {'ide'})
        x = up['ide']
        self.assertTrue(np.all(np.diff(x['t']) > 0))
        self.assertEqual(x['at_limit'].dtype, np.bool_)
        self.assertAlmostEqual(x['rg'][0], 1.0)
        self.assertTrue(np.all(np.diff(x['rg']) > 0))
        down = pushbelt.shift(law='ide', transient=True, fp_fs=psi - 0.2, duration=0.2, dt=1e-3, every=10)['ide']
        self.assertTrue(np.all(np.diff(down['rg']) < 0))
        schedule = {'t': [0.0, 0.1], 'Fp': [26000.0, 26000.0], 'Fs': [20000.0, 20000.0], 'wp': [100.0, 100.0], 'Tp': [0.0, 0.0]}
        y = pushbelt.shift(law='ide', transient=True, schedule=schedule, duration=0.1, dt=1e-3)['ide']
        self.assertTrue(np.all(np.isfinite(y['rg'])))
        with self.assertRaises(ValueError) as e:
            pushbelt.shift(transient=True, schedule={'t': [0.0]})
        self.assertIn('schedule', str(e.exception))


if __name__ == '__main__':
    unittest.main()
