"""Copy kb/, rules/ and frames/ into a built wheel, but not into an editable install.

An installed wheel has no checkout beside it, so it carries the knowledge files as
``tcar_asp/_resources`` (``config.resource_root`` looks there last). An editable install
reads them from the checkout; copying them into site-packages as well left a stale
``tcar_asp/_resources`` there, which became a namespace package shadowing nothing but
the real one once the editable ``.pth`` file was gone. Hatchling's ``force-include``
applies to both builds, so the copy is made here, for the standard build only.
"""

from __future__ import annotations

from typing import Any

from hatchling.builders.hooks.plugin.interface import BuildHookInterface


class ResourcesHook(BuildHookInterface):
    PLUGIN_NAME = "resources"

    def initialize(self, version: str, build_data: dict[str, Any]) -> None:
        if version == "standard":
            build_data["force_include"].update(self.config.get("resources", {}))
