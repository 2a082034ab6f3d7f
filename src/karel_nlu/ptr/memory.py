"""Discourse memory: what "it", "them", "that" and "one" refer to.

Updated after every instruction and question with what was mentioned,
held and moved, so pronouns resolve across turns and not only to the thing
in the gripper (SHRDLU's "By 'it', I assume you mean ...")."""

from __future__ import annotations

from dataclasses import dataclass, field, replace


@dataclass(frozen=True)
class Memory:
    it: str | None = None  # the last single thing mentioned or acted on
    them: tuple[str, ...] = ()  # the last group of things mentioned
    kind: str | None = None  # the last kind of thing named ("the yellow one")
    colors: tuple[str, ...] = ()  # and its colours ("the small red block ... the large one")
    mentioned: tuple[str, ...] = field(default=())  # in order, most recent last
    last_turn: tuple[str, ...] = ()  # what the last instruction or question spoke of

    def mention(self, ids: tuple[str, ...] | list[str], kind: str | None = None,
                colors: tuple[str, ...] | None = None) -> Memory:
        ids = tuple(dict.fromkeys(ids))
        if not ids:
            return self
        it = ids[-1] if len(ids) == 1 else self.it
        them = ids if len(ids) > 1 else self.them
        mentioned = tuple(m for m in self.mentioned if m not in ids) + ids
        return replace(self, it=it, them=them, kind=kind or self.kind,
                       colors=self.colors if colors is None else colors, mentioned=mentioned[-20:])

    def turn(self, ids) -> Memory:
        """Close a turn: what it spoke of is what 'it' competes with next."""
        return replace(self, last_turn=tuple(dict.fromkeys(ids)))

    def forget(self, tid: str) -> Memory:
        """A thing that is gone (a diamond back in the bag) cannot be 'it'."""
        return replace(self, it=None if self.it == tid else self.it,
                       them=tuple(t for t in self.them if t != tid),
                       mentioned=tuple(t for t in self.mentioned if t != tid))
