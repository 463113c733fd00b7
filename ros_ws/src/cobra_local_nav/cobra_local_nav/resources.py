"""Where this package's installed files live (its share/ directory, via the ament index)."""

from cobra_common.share import share_file


def config_path(name: str):
    """Path of config/<name> installed with cobra_local_nav."""
    return share_file("cobra_local_nav", "config", name)
