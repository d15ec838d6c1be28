"""`./ingress SUBCOMMAND`: every module in this package with add_parser(subparsers) and run(args) is a subcommand."""
