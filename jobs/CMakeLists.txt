# The jobs are data; nothing to build here yet.
