#!/usr/bin/env bash
# The runtime links no compiler code, no XML parser and no image decoder: check the symbols
# of the `orrery` binary. (Its one decoded image, `render --reference`'s screenshot, goes
# through libpng's simplified reader, png_image_*, in orrery_reference; no scene's texture does.)
# Usage: runtime_links_test.sh PATH_TO_ORRERY
set -euo pipefail
binary=$1
symbols=$(nm -C "$binary")
status=0
for forbidden in 'tinyxml2::' 'stbi_load' 'stbi__jpeg' 'png_read_info' 'jpeg_read_header' 'orrery::decode_image' 'orrery::compile_scene' 'orrery::read_scene' 'orrery::tessellate'; do
  if grep -q -- "$forbidden" <<<"$symbols"; then
    echo "FAIL: $binary contains $forbidden"
    status=1
  fi
done
# And the runtime does link what it needs: a sanity check that nm read the right file.
grep -q 'orrery::verify_blob' <<<"$symbols" || { echo "FAIL: no verify_blob in $binary"; status=1; }
[ "$status" -eq 0 ] && echo "PASS: $binary links no compiler, XML or image-decoding code"
exit "$status"
