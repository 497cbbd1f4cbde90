import numpy as np
import pytest

from ttp_drake.perception import classify
from ttp_drake.task.categories import CATEGORY_NAMES, extents_m, palette


def test_hsv_of_primaries():
    hsv = classify.rgb_to_hsv(np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [0.5, 0.5, 0.5]]))
    assert np.allclose(hsv[:, 0], [0, 120, 240, 0]) and np.allclose(hsv[:, 1], [1, 1, 1, 0])


@pytest.mark.parametrize("name", CATEGORY_NAMES)
def test_palette_colour_shaded_or_highlighted_keeps_its_category(name):
    rgb = palette()[name]
    for shade in (1.0, 0.5, 0.25):
        assert classify.classify_colour(rgb * shade) == name
    assert classify.classify_colour(0.8 * rgb + 0.15) == name  # a specular highlight


@pytest.mark.parametrize("rgb", [(0.80, 0.72, 0.60), (0.55, 0.57, 0.62), (0.93, 0.93, 0.92),
                                 (0.02, 0.0, 0.03)])
def test_furniture_colours_are_neutral(rgb):
    assert classify.classify_colour(np.array(rgb)) == "neutral"


@pytest.mark.parametrize("rgb", [(0.5, 0.9, 0.1), (0.1, 0.9, 0.6), (0.5, 0.1, 0.9), (0.9, 0.1, 0.5)])
def test_colours_off_the_palette_are_unknown_not_forced(rgb):
    assert classify.classify_colour(np.array(rgb)) == classify.UNKNOWN_CATEGORY


def test_labels_per_point():
    rgb = np.array([palette()["cup"], palette()["glass"], [0.5, 0.5, 0.5], [0.5, 0.1, 0.9]])
    assert list(classify.colour_labels(rgb)) == [CATEGORY_NAMES.index("cup"), CATEGORY_NAMES.index("glass"),
                                                 classify.NEUTRAL, classify.UNKNOWN]


def test_size_check_accepts_smaller_rejects_larger():
    e = extents_m("small_bowl")
    assert classify.size_consistent("small_bowl", e, in_rack=False)[0]
    assert classify.size_consistent("small_bowl", 0.5 * e, in_rack=False)[0]  # partly seen
    ok, why = classify.size_consistent("small_plate", extents_m("big_bowl"), in_rack=False)
    assert not ok and "height" in why and "small_plate" in why
    # a plate on edge in a rack is tall, not wide
    tall = classify.standing_extents_m("big_plate", in_rack=True)
    assert classify.size_consistent("big_plate", tall, in_rack=True)[0]
    assert not classify.size_consistent("big_plate", tall, in_rack=False)[0]


@pytest.mark.parametrize("name", CATEGORY_NAMES)
def test_nearest_known_object_of_each_box_is_itself(name):
    e = extents_m(name)
    assert classify.nearest_known_object(e[[1, 0, 2]] * 1.03) == name  # turned a quarter, a bit larger


def test_lookup_table_labels_equal_the_direct_nearest_hue():
    rng = np.random.default_rng(0)
    rgb = rng.uniform(0, 1, (5000, 3))
    hsv = classify.rgb_to_hsv(rgb)
    direct = classify.hue_label(hsv[:, 0], classify.ColourConfig().max_hue_deg)
    lut = classify.colour_labels(rgb)
    coloured = lut != classify.NEUTRAL
    # equal except within the table's 0.1 degree of a threshold
    assert np.mean(lut[coloured] == direct[coloured]) > 0.995
