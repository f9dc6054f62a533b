"""Lesson 12 panel: the veterans' self-test judges answers and reveals them on request."""

import pytest

from masslib.interactive.refresher import QUESTIONS, build_self_test, judge


@pytest.fixture(scope="module")
def panel():
    return build_self_test()


def _pick(key):
    return next(k for k, q in enumerate(QUESTIONS) if q.key == key)


def test_questions_follow_the_report(panel):
    by_key = {q.key: q.answer() for q in QUESTIONS}
    assert by_key["separation"] == pytest.approx(44.0, abs=0.05)  # eq 5-1, 44.0 mph
    assert by_key["weighted"] == pytest.approx(0.65)  # chapter V Ford
    assert by_key["restitution"] == pytest.approx(0.146, abs=0.001)  # errata: 0.146, not 0.158
    assert by_key["filter"] == pytest.approx(0.0476, abs=1e-4)  # errata eq 6-12
    assert by_key["worst"] == pytest.approx(5.47, abs=0.01)  # errata: 5.47 s
    assert by_key["beta"] == pytest.approx(0.875)  # corrected eq 3-22


def test_answer_is_judged_and_picture_changes(panel):
    panel.controls["question"].value = _pick("separation")
    assert panel.status == "empty" and "Answer:" not in panel.readout.value
    before = panel.png()
    panel.controls["answer"].value = "44.0"
    assert panel.status == "right" and "correct" in panel.readout.value
    panel.controls["answer"].value = "64.6"  # ft/s, not mph
    assert panel.status == "wrong"
    panel.controls["question"].value = _pick("beta")
    assert panel.png() != before
    # a new question clears the old answer
    assert panel.values["answer"] == "" and panel.status == "empty"


def test_reveal_shows_value_and_explanation(panel):
    panel.controls["question"].value = _pick("restitution")
    panel.controls["reveal"].value = True
    assert "Answer: 0.1465" in panel.readout.value and "0.158" in panel.readout.value
    panel.controls["answer"].value = "0.158"  # the report's scalar definition is rejected
    assert panel.status == "wrong"


def test_judge_rejects_text_and_accepts_both_skid_constants():
    q = QUESTIONS[_pick("skid")]
    assert judge(q, "fifty")[0] == "bad"
    assert judge(q, "50.15")[0] == "right" and judge(q, "50.2")[0] == "right"
    assert judge(q, "42")[0] == "wrong"
