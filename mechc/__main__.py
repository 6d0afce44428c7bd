"""``python -m mechc`` runs the command line, like the ``mechc`` script."""

from .cli import main

main()
