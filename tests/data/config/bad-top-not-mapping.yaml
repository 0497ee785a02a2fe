# loader test fixture (tests/test_config.c registers kind 'probe' and scheduler 'tsched')
- name: a
- name: b
