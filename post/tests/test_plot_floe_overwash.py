"""post/plot_floe_overwash.py: the water-on-the-plate measure on synthetic particle sets."""

import unittest

import numpy as np

import plot_floe_overwash as ow


def plate(x0=1.0, x1=2.0, y0=0.245, layers=4, ds=0.0025, tilt=0.0):
    """A plate lattice of `layers` rows, rotated by `tilt` rad about (x0, y0)."""
    xs = x0 + ds * (0.5 + np.arange(round((x1 - x0) / ds)))
    ys = y0 + ds * (0.5 + np.arange(layers))
    X, Y = np.meshgrid(xs, ys)
    p = np.column_stack([X.ravel() - x0, Y.ravel() - y0])
    c, s = np.cos(tilt), np.sin(tilt)
    p = p @ np.array([[c, s], [-s, c]])
    return p + [x0, y0]


def water(x0, x1, y0, y1, dx=0.005):
    xs = x0 + dx * (0.5 + np.arange(round((x1 - x0) / dx)))
    ys = y0 + dx * (0.5 + np.arange(round((y1 - y0) / dx)))
    X, Y = np.meshgrid(xs, ys)
    return np.column_stack([X.ravel(), Y.ravel()])


class WaterOnPlate(unittest.TestCase):
    def test_water_below_and_beside_the_plate_does_not_count(self):
        solid = plate()
        fluid = np.vstack([water(0.0, 3.0, 0.0, 0.245), water(0.5, 1.0, 0.245, 0.25),
                           water(2.0, 2.5, 0.245, 0.25)])
        volume, depth, top = ow.water_on_plate(fluid, solid, 0.0025, 0.005**2)
        self.assertEqual(volume, 0.0)
        self.assertEqual(depth, 0.0)
        self.assertAlmostEqual(top, 0.245 + 3.5 * 0.0025)

    def test_a_layer_on_top_counts_its_area_and_depth(self):
        solid = plate()
        # a 1 cm layer over x = 1.2 ... 1.6: 80 x 2 particles of 5 mm, 4 cm² per m of span
        fluid = np.vstack([water(0.0, 3.0, 0.0, 0.245), water(1.2, 1.6, 0.255, 0.265)])
        volume, depth, _ = ow.water_on_plate(fluid, solid, 0.0025, 0.005**2)
        self.assertAlmostEqual(volume, 0.4 * 0.01, places=9)
        # the layer's top is at 0.265, the plate's surface at 0.255: 10 mm deep
        self.assertAlmostEqual(depth, 0.01, places=9)

    def test_a_tilted_plate_follows_its_own_top(self):
        # tilted by 2 degrees: its top rises 35 mm over the length, above the flat water level
        # at the far end; water just under that top is not on the plate, water above it is
        tilt = np.radians(2.0)
        solid = plate(tilt=tilt)
        cx, topy = ow.top_surface(solid, 0.0025)
        self.assertLess(abs(np.polyfit(cx, topy, 1)[0] - np.tan(tilt)), 1e-3)
        under = np.column_stack([cx[::8], topy[::8] - 0.003])
        over = np.column_stack([cx[::8], topy[::8] + 0.003])
        self.assertEqual(ow.water_on_plate(under, solid, 0.0025, 1.0)[0], 0.0)
        self.assertEqual(ow.water_on_plate(over, solid, 0.0025, 1.0)[0], float(len(over)))


if __name__ == "__main__":
    unittest.main()
