import pytest

from ttp_drake.errors import UserError
from ttp_drake.task import preferences as P


def test_space_size_and_split():
    assert len(P.space()) == 1344
    names = [p.canonical_name for p in P.space()]
    assert len(set(names)) == 1344
    unseen = {p.canonical_name for p in P.unseen_test()}
    pool = {p.canonical_name for p in P.training_pool()}
    assert len(unseen) == 100 and len(pool) == 1244 and not unseen & pool
    assert [p.canonical_name for p in P.training()[:3]] == [p.canonical_name for p in P.TABLE_1]
    assert P.seen_test() == P.training()


def test_space_follows_table_1():
    for p in P.space():
        assert {"cup", "glass"} <= set(p.top)
        assert {"big_plate", "big_bowl", "tray"} <= set(p.bottom)
        assert sorted(p.top + p.bottom) == sorted(P.CATEGORY_NAMES)


def test_split_is_stable():
    # the split is part of the contract: these must never change
    assert P.unseen_test()[0].canonical_name == "top-Tpgc-BstbP"
    assert P.training()[3].canonical_name == "bottom-Tspcg-BtPb"


def test_load_one_or_a_list(tmp_path):
    f = tmp_path / "p.yaml"
    f.write_text("name: bottom-first-bowls\nfirst_rack: bottom\ntop: [small_plate, glass, cup]\n"
                 "bottom: [big_bowl, tray, big_plate, small_bowl]\n")
    (p,) = P.load(f)
    assert p.name == "bottom-first-bowls" and p.rack_order == ("bottom", "top")
    assert p.rack_of("small_bowl") == "bottom"
    f.write_text(P.dump(list(P.training())))
    assert [q.canonical_name for q in P.load(f)] == [q.canonical_name for q in P.training()]


def test_a_category_left_out_goes_to_the_sink(tmp_path):
    f = tmp_path / "p.yaml"
    f.write_text("first_rack: top\ntop: [cup]\nbottom: [big_plate]\n")
    (p,) = P.load(f)
    assert p.rack_of("glass") is None


@pytest.mark.parametrize(
    "text, field, value",
    [
        ("first_rack: top\ntop: [cup]\nbottom: []\ncolour: red\n", "colour", "'red'"),
        ("first_rack: top\ntop: [cup, mug]\nbottom: []\n", "top", "'mug'"),
        ("first_rack: top\ntop: [cup]\nbottom: [cup]\n", "bottom", "'cup'"),
        ("first_rack: middle\ntop: [cup]\nbottom: []\n", "first_rack", "'middle'"),
    ],
)
def test_bad_preference_files_name_file_field_and_value(tmp_path, text, field, value):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    with pytest.raises(UserError) as e:
        P.load(f)
    msg = str(e.value)
    assert str(f) in msg and f"{field}: {value}" in msg and "\n" not in msg


def test_the_same_preference_twice_under_two_names_is_an_error(tmp_path):
    f = tmp_path / "p.yaml"
    one = "first_rack: top\n  top: [cup]\n  bottom: [tray]\n"
    f.write_text(f"- name: a\n  {one}- name: b\n  {one}")
    with pytest.raises(UserError, match=r"name: 'b': the same preference as 'a'"):
        P.load(f)
