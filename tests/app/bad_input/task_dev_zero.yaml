# A device named as the task file: refused unread.
scene: task_dev_zero
task_file: /dev/zero
