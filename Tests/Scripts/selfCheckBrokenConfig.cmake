# Copies the shipped configuration, breaks one file at a time and checks that
# "mcsda selfcheck" fails with exit code 2 and a message naming what is wrong.
# Arguments: -DMCSDA=<mcsda binary> -DCONFIG=<Config folder> -DWORK=<scratch folder>

function(expect_failure name file from to expected)
  file(REMOVE_RECURSE ${WORK}/${name})
  file(COPY ${CONFIG}/ DESTINATION ${WORK}/${name})
  file(READ ${WORK}/${name}/${file} text)
  if(from STREQUAL "")
    string(APPEND text "${to}")
  else()
    string(FIND "${text}" "${from}" position)
    if(position EQUAL -1)
      message(FATAL_ERROR "${name}: '${from}' not found in ${file}")
    endif()
    string(REPLACE "${from}" "${to}" text "${text}")
  endif()
  file(WRITE ${WORK}/${name}/${file} "${text}")
  execute_process(COMMAND ${MCSDA} selfcheck --config ${WORK}/${name}
                  RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE error)
  if(NOT result EQUAL 2)
    message(FATAL_ERROR "${name}: expected exit code 2, got ${result}\n${output}${error}")
  endif()
  if(NOT error MATCHES "${expected}")
    message(FATAL_ERROR "${name}: expected a message matching '${expected}', got:\n${error}")
  endif()
  message(STATUS "${name}: ${error}")
endfunction()

expect_failure(badNumber Locations/Default/fieldDimensions.cfg "centerCircleRadius = 750;" "centerCircleRadius = wide;"
               "fieldDimensions.cfg:35: attribute 'centerCircleRadius': 'wide' is not a number")
expect_failure(unknownAttribute Locations/Default/ballSpecification.cfg "" "spin = 3;\n"
               "ballSpecification.cfg:[0-9]+: unknown attribute 'spin'")
expect_failure(missingSemicolon Scenarios/Default/behaviorControl.cfg "rootCard = GameControlCard;" "rootCard = GameControlCard"
               "behaviorControl.cfg:[0-9]+: expected ';' after the value of 'rootCard'")
expect_failure(unknownModule Scenarios/Default/threads.cfg "provider = FieldBallProvider;" "provider = FieldBallMaker;"
               "threads.cfg: thread Cognition: unknown module 'FieldBallMaker'")
expect_failure(unknownCard Scenarios/Default/BehaviorControl/gameplayCard.cfg "    BaselineStrikerCard," "    StrikerCard,"
               "gameplayCard.cfg:[0-9]+: .*unknown card 'StrikerCard'")
expect_failure(unknownRootCard Scenarios/Default/behaviorControl.cfg "rootCard = GameControlCard;" "rootCard = GameCard;"
               "behaviorControl.cfg:[0-9]+: attribute 'rootCard': 'GameCard' must be one of: ")
expect_failure(heldOutSeedsUsed Learning/seeds.cfg "first = 100001; last = 100040;" "first = 60; last = 100040;"
               "seeds.cfg: the held-out seeds 60-100040 overlap the seeds 1-100 used for collecting the demonstrations")
