# Turns a text file into a C++ raw string constant (kExampleMissionYaml).
file(READ ${IN} content)
file(WRITE ${OUT} "static const char* const kExampleMissionYaml = R\"AUVEMBED(${content})AUVEMBED\";\n")
