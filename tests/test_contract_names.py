"""The contract's topic names are typed once (cobra_common.contract.Topic): no node, observer
or recorder creates a publisher or a subscription on a contract topic spelled out again."""

import ast
from pathlib import Path

from cobra_common.contract import TOPIC_TYPES, Topic

ROOT = Path(__file__).resolve().parents[1]
NAMES = set(TOPIC_TYPES) | {Topic.DIAGNOSTICS}


def spelled_out(path: Path) -> list[str]:
    """create_publisher/create_subscription calls of a file whose topic is a contract name typed
    as a string (the topic is their second argument)."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) \
                and node.func.attr in ("create_publisher", "create_subscription") and len(node.args) >= 2:
            topic = node.args[1]
            if isinstance(topic, ast.Constant) and topic.value in NAMES:
                found.append(f"{path.relative_to(ROOT)}:{node.lineno} {topic.value}")
    return found


def test_no_contract_topic_is_typed_again():
    files = [p for p in (ROOT / "ros_ws" / "src").glob("*/cobra_*/*.py")] + sorted((ROOT / "scripts").rglob("*.py"))
    assert len(files) > 20
    found = [hit for path in sorted(files) for hit in spelled_out(path)]
    assert not found, "use cobra_common.contract.Topic:\n" + "\n".join(found)


def test_the_topic_table_is_briefs():
    """BRIEF.md §3's 13 topics, each with its message type, and every Topic name among them."""
    names = {v for k, v in vars(Topic).items() if k.isupper()}
    assert set(TOPIC_TYPES) == names - {Topic.DIAGNOSTICS} and len(TOPIC_TYPES) == 13
    assert all(name.startswith("/") and kind.count("/msg/") == 1 for name, kind in TOPIC_TYPES.items())
