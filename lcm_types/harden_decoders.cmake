# Run with cmake -DHEADERS="a.hpp;b.hpp" -P harden_decoders.cmake, right after lcm-gen.
#
# lcm-gen's C++ decoders (LCM 1.4) trust lengths read from the datagram: a string length of
# zero or below makes assign() copy (size_t)(len − 1) bytes — a std::length_error, or a read of
# 2 GiB past the buffer for INT32_MIN — and an array count is passed to resize() unchecked, so
# one datagram can allocate gigabytes. Every string must hold at least its terminating NUL and
# every element at least one byte, so a count larger than the bytes left cannot be right: the
# decoders are made to return −1 (does not decode) for both.
foreach(header IN LISTS HEADERS)
  file(READ "${header}" text)
  string(REGEX REPLACE "if\\(__([A-Za-z0-9_]+)_len__ > maxlen - pos\\) return -1;"
         "if(__\\1_len__ < 1 || __\\1_len__ > maxlen - pos) return -1;" text "${text}")
  string(REGEX REPLACE "([ ]*)this->([A-Za-z0-9_]+)\\.resize\\(this->([A-Za-z0-9_]+)\\);"
         "\\1if(this->\\3 < 0 || this->\\3 > maxlen - pos) return -1;\n\\1this->\\2.resize(this->\\3);" text "${text}")
  file(WRITE "${header}" "${text}")
endforeach()
