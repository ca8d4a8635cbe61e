"""The core package names no component: everything component-specific lives in plugins."""

from __future__ import annotations

import io
import re
import tokenize

from support import REPO

COMPONENT_WORDS = {
    "engine", "ice", "motor", "generator", "gen", "em", "battery", "bat", "planetary", "psd",
    "gearbox", "gear", "brake", "clutch", "fuel", "soc", "wheel", "ring", "sun", "carrier",
    "flange", "supercap", "capacitor", "bsfc", "inverter",
}


def words(identifier: str) -> list[str]:
    spaced = re.sub(r"([a-z0-9])([A-Z])", r"\1_\2", identifier)
    return [w.lower() for w in spaced.split("_") if w]


def test_core_identifiers_name_no_component():
    offenders = []
    for path in sorted((REPO / "ashev").rglob("*.py")):
        for token in tokenize.generate_tokens(io.StringIO(path.read_text()).readline):
            if token.type == tokenize.NAME:
                hits = COMPONENT_WORDS.intersection(words(token.string))
                if hits:
                    offenders.append(f"{path.relative_to(REPO)}:{token.start[0]} {token.string}")
    assert not offenders, "\n".join(offenders)
