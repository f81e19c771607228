"""First-party hds task plugins, registered through the ``hds.tasks`` entry-point group."""
