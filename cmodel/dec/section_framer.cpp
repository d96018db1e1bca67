#include "dec/section_framer.h"

namespace famc {

bool read_section(ByteSource& src, SectionBytes& section) {
  section.count_offset = src.position();
  section.data.clear();
  if (!read_u32le(src, section.declared)) return false;
  uint8_t byte;
  while (section.data.size() < section.declared && src.next_byte(byte)) section.data.push_back(byte);
  return true;
}

}  // namespace famc
