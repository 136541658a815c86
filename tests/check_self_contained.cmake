# The shipped text refers only to what a clone contains: no background notes kept outside the
# repository and no issue-tracker numbers, in code, docs, data, models, scenarios or the report
# text (which comes from apps/ and data/). CHANGELOG.md keeps its history and is not checked.
# Run as: cmake -DSOURCE_DIR=<repo> -P check_self_contained.cmake
set(dirs apps bench cmake control controllers data design docs examples firmware fuzz interop models
         scenarios scripts sim src tests tune tuning)
set(globs "${SOURCE_DIR}/README.md" "${SOURCE_DIR}/CMakeLists.txt")
foreach(dir ${dirs})
  foreach(ext md cpp hpp h c ino toml txt cmake in sh py m fll fis fld json yml gp)
    list(APPEND globs "${SOURCE_DIR}/${dir}/*.${ext}")
  endforeach()
endforeach()
file(GLOB_RECURSE files LIST_DIRECTORIES false ${globs})
list(FILTER files EXCLUDE REGEX "/build/|/\\.git/")
list(REMOVE_ITEM files "${CMAKE_CURRENT_LIST_FILE}")

# Each entry: a regular expression and what it means.
set(forbidden
  "plant-model\\.md|paper-notes\\.md|paper-text\\.txt|fuzzy-formats\\.md|architecture\\.md"
  "notes kept outside the repository (cite docs/plant.md, docs/paper.md or a public source)"
  "shared/reference|shared/design|/work/"
  "a path outside the repository"
  "(^|[^A-Za-z/])[Ii]ssues?[ -]?#?[0-9]"
  "an issue-tracker number")

set(found "")
list(LENGTH forbidden count)
foreach(file ${files})
  file(READ "${file}" text)
  set(i 0)
  while(i LESS count)
    list(GET forbidden ${i} pattern)
    math(EXPR j "${i} + 1")
    list(GET forbidden ${j} meaning)
    if(text MATCHES "${pattern}")  # rare: only then look for the lines
      file(RELATIVE_PATH rel "${SOURCE_DIR}" "${file}")
      file(STRINGS "${file}" lines REGEX "${pattern}" ENCODING UTF-8)
      foreach(line IN LISTS lines)
        string(APPEND found "\n${rel}: ${meaning}: ${line}")
      endforeach()
    endif()
    math(EXPR i "${i} + 2")
  endwhile()
endforeach()
list(LENGTH files checked)
if(found)
  message(FATAL_ERROR "references to things a clone does not contain:${found}")
endif()
message(STATUS "${checked} files refer only to the repository and public sources")
