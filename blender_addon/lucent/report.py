"""Warnings collected while syncing a scene: each message once, in order.

Material fallbacks, missing textures and unsupported features end up here;
the engine reports each with self.report({'WARNING'}, ...) once and copies
them into last_render_info()['warnings'].
"""


class Warnings:
    def __init__(self):
        self._items = []
        self._seen = set()

    def add(self, message):
        """Adds `message` unless it is already there; True when it was new."""
        if message in self._seen:
            return False
        self._seen.add(message)
        self._items.append(message)
        return True

    def extend(self, messages):
        for m in messages:
            self.add(m)

    def __iter__(self):
        return iter(list(self._items))

    def __len__(self):
        return len(self._items)

    def list(self):
        return list(self._items)
