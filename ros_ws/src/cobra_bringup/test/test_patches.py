"""evaluate.py patches' cell (cobra_bringup.evaluation.patches.patch_cell): a switch runs with its
kwargs changed, and with errors put into its choices (oracle.FlipErrors) it runs other episodes;
a majority vote (oracle.MajorityVote) over joints that agree changes nothing."""

from cobra_bringup.evaluation.patches import patch_cell
from cobra_local_nav.library import NEXT_LIBRARY


def test_a_switch_cell_takes_changed_kwargs_and_flip_errors():
    seeds, short = [(100000, 30000)], {"episode_time": 3.0}
    job = ("skin_switch", "T3", seeds, NEXT_LIBRARY, short)
    plain = patch_cell(job + ({},))
    again = patch_cell(job + ({"threshold_deg": 11.0},))            # the spec's own threshold
    flipped = patch_cell(job + ({"flip": {"rate": 1.0, "per": "body"}},))
    voted = patch_cell(job + ({"vote": True},))       # the whole skin's joints agree already
    assert plain[:2] == ("skin_switch", "T3") and len(plain[2]) == 1
    assert again[2] == plain[2] and voted[2] == plain[2]
    assert flipped[2] != plain[2]             # every choice turned to the other gait: another episode
