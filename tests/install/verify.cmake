# ctest install.verify: the installed relsph verify and its report, run from outside the source
# tree on the prefix of install.setup; the data (scenes, baselines, report scripts) must come
# from <prefix>/DATADIR, and a relsph executable without them must refuse to run.
#   cmake -DROOT=... -DBINDIR=bin -DDATADIR=share/relsph -P verify.cmake
set(prefix "${ROOT}/prefix")
set(relsph "${prefix}/${BINDIR}/relsph")
set(data "${prefix}/${DATADIR}")
set(work "${ROOT}/work")
file(MAKE_DIRECTORY "${work}")

# run(<expected exit status> <stderr must contain, or "">  args...)
function(run expected needle)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${work}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REPLACE ";" " " cmd "${ARGN}")
  if(NOT rc EQUAL expected)
    message(FATAL_ERROR "${cmd}: exit status ${rc}, expected ${expected}\n${out}${err}")
  endif()
  if(needle AND NOT err MATCHES "${needle}")
    message(FATAL_ERROR "${cmd}: stderr lacks '${needle}':\n${err}")
  endif()
  message(STATUS "ok (${rc}): ${cmd}")
endfunction()

# The cheapest standard scene, its gates against the installed baseline, and the report.
run(0 "" "${relsph}" verify --suite standard --tier quick --scenes sine_advection --jobs 1
    --no-progress --report "${work}/report")
foreach(f report.md report.html metrics.json)
  if(NOT EXISTS "${work}/report/${f}")
    message(FATAL_ERROR "the installed relsph verify wrote no ${work}/report/${f}")
  endif()
endforeach()
# A stress case, from the installed stress scenes and baseline.
run(0 "" "${relsph}" verify --suite stress --tier quick --scenes cfl_0p6 --jobs 1 --no-progress --no-report
    --report "${work}/stress")
# The scenes are the installed ones (the message names the directory searched).
string(REPLACE "+" "\\+" data_re "${data}")
run(2 "no scene named 'no_such_scene' in ${data_re}/verification/scenes" "${relsph}" verify
    --suite standard --scenes no_such_scene --no-progress --no-report --report "${work}/none")

# A copy of the executable with no share directory next to it: a clear error, exit status 2;
# with --data-dir it runs (the cached runs of the first call are reused).
file(COPY "${relsph}" DESTINATION "${ROOT}/lonely/bin")
run(2 "no relsph data directory .*pass --data-dir" "${ROOT}/lonely/bin/relsph" verify
    --suite standard --scenes sine_advection --no-progress --no-report --report "${work}/report")
run(2 "--data-dir: '${ROOT}/nowhere' is not a directory" "${ROOT}/lonely/bin/relsph" verify
    --data-dir "${ROOT}/nowhere" --suite standard --scenes sine_advection --no-report)
run(0 "" "${ROOT}/lonely/bin/relsph" verify --data-dir "${data}" --suite standard --tier quick
    --scenes sine_advection --jobs 1 --no-progress --no-report --report "${work}/report")
