"""``$name$`` templates (the UCM tournament tool's ``robocupTemplate.dsc``, spec §2.11 item 2).

The tool fills a template by plain text replacement and puts a preamble in front of it;
:func:`fill_template` does the replacement, and refuses to leave a live placeholder unfilled.
"""

from __future__ import annotations

import re

from tbsim.errors import TbsimError

from .preprocessor import find_placeholders
from .source import SourceText

_PLACEHOLDER = re.compile(r"\$([^\s$]+)\$")


def fill_template(text: str, values: dict[str, str]) -> str:
    """Replace every ``$name$`` whose name is in ``values``; error if a live one stays unfilled.

    Replacement is textual (comments included), as the tournament tool does it. A placeholder
    that remains in live text (outside comments and quoted text) is a :class:`TbsimError`.
    """

    def fill(match: re.Match[str]) -> str:
        name = match.group(1)
        return str(values[name]) if name in values else match.group(0)

    filled = _PLACEHOLDER.sub(fill, text)
    missing = find_placeholders(filled)
    if missing:
        source = SourceText("<template>", filled)
        names = ", ".join(dict.fromkeys(f"${p.name}$" for p in missing))
        raise source.error(
            f"fill_template: no value for the placeholder{'s' if len(missing) > 1 else ''} {names}",
            source.pos(missing[0].offset),
        )
    return filled
