# Turns a text file into a C++ raw string constant: NAME (default kExampleMissionYaml) = IN's text.
if(NOT DEFINED NAME)
  set(NAME kExampleMissionYaml)
endif()
file(READ ${IN} content)
file(WRITE ${OUT} "static const char* const ${NAME} = R\"AUVEMBED(${content})AUVEMBED\";\n")
