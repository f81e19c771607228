"""The first line every benchmark prints: when, and on what machine."""

from __future__ import annotations

import datetime
import os
import platform


def machine_line() -> str:
    """``date: … machine: x86_64, 2 cores, Linux 6.18…, python 3.11.7``."""
    return (
        f"date: {datetime.date.today()}  machine: {platform.machine()}, {os.cpu_count()} "
        f"cores, {platform.system()} {platform.release()}, python {platform.python_version()}"
    )
