# Script mode: writes OUT, a C++ file defining `std::string_view SYMBOL` with the bytes of IN.
file(READ ${IN} hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
file(WRITE ${OUT} "#include <string_view>\nnamespace pushbelt::embedded {\nstatic const char ${SYMBOL}_data[] = {${bytes} 0};\n"
     "extern const std::string_view ${SYMBOL}(${SYMBOL}_data, sizeof(${SYMBOL}_data) - 1);\n}\n")
