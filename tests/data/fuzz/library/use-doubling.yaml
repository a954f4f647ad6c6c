# Found while fuzzing (by review of what fuzz_library reaches): each type uses the next twice, so
# t0 expands to 2^40 sub-tasks; the library check walked every path (a hang at load).
format: officebot-library/1
version: 1
commands:
  t0:
    subtasks:
      - {use: t1}
      - {use: t1}
  t1:
    subtasks:
      - {use: t2}
      - {use: t2}
  t2:
    subtasks:
      - {use: t3}
      - {use: t3}
  t3:
    subtasks:
      - {use: t4}
      - {use: t4}
  t4:
    subtasks:
      - {use: t5}
      - {use: t5}
  t5:
    subtasks:
      - {use: t6}
      - {use: t6}
  t6:
    subtasks:
      - {use: t7}
      - {use: t7}
  t7:
    subtasks:
      - {use: t8}
      - {use: t8}
  t8:
    subtasks:
      - {use: t9}
      - {use: t9}
  t9:
    subtasks:
      - {use: t10}
      - {use: t10}
  t10:
    subtasks:
      - {use: t11}
      - {use: t11}
  t11:
    subtasks:
      - {use: t12}
      - {use: t12}
  t12:
    subtasks:
      - {use: t13}
      - {use: t13}
  t13:
    subtasks:
      - {use: t14}
      - {use: t14}
  t14:
    subtasks:
      - {use: t15}
      - {use: t15}
  t15:
    subtasks:
      - {use: t16}
      - {use: t16}
  t16:
    subtasks:
      - {use: t17}
      - {use: t17}
  t17:
    subtasks:
      - {use: t18}
      - {use: t18}
  t18:
    subtasks:
      - {use: t19}
      - {use: t19}
  t19:
    subtasks:
      - {use: t20}
      - {use: t20}
  t20:
    subtasks:
      - {use: t21}
      - {use: t21}
  t21:
    subtasks:
      - {use: t22}
      - {use: t22}
  t22:
    subtasks:
      - {use: t23}
      - {use: t23}
  t23:
    subtasks:
      - {use: t24}
      - {use: t24}
  t24:
    subtasks:
      - {use: t25}
      - {use: t25}
  t25:
    subtasks:
      - {use: t26}
      - {use: t26}
  t26:
    subtasks:
      - {use: t27}
      - {use: t27}
  t27:
    subtasks:
      - {use: t28}
      - {use: t28}
  t28:
    subtasks:
      - {use: t29}
      - {use: t29}
  t29:
    subtasks:
      - {use: t30}
      - {use: t30}
  t30:
    subtasks:
      - {use: t31}
      - {use: t31}
  t31:
    subtasks:
      - {use: t32}
      - {use: t32}
  t32:
    subtasks:
      - {use: t33}
      - {use: t33}
  t33:
    subtasks:
      - {use: t34}
      - {use: t34}
  t34:
    subtasks:
      - {use: t35}
      - {use: t35}
  t35:
    subtasks:
      - {use: t36}
      - {use: t36}
  t36:
    subtasks:
      - {use: t37}
      - {use: t37}
  t37:
    subtasks:
      - {use: t38}
      - {use: t38}
  t38:
    subtasks:
      - {use: t39}
      - {use: t39}
  t39:
    subtasks:
      - {use: t40}
      - {use: t40}
  t40:
    subtasks:
      - {name: go, modules: [{module: go-to-room, room: departure}]}
