"""The clutch's tests load plugins through their entry points, as a user's installation does."""

from __future__ import annotations

import pytest

from ashev import plugins


@pytest.fixture(autouse=True)
def installed_plugins(monkeypatch):
    monkeypatch.setenv(plugins.AUTOLOAD_ENV, "0")
    plugins._default_registry.cache_clear()
    yield
    plugins._default_registry.cache_clear()
