"""`ttp-drake` subcommands, one module per area; see `ttp_drake.cli`."""
