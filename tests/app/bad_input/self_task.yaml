# The task file is this file itself.
scene: self_task
task_file: self_task.yaml
