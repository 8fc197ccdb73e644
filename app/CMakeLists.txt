# The etalon command.
