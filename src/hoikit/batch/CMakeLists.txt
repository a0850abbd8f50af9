# hoikit batch: any session stage over many sessions, on this machine or as Slurm job
# arrays, resumable through per-session manifests (docs/batch.md). Stages run as hoikit
# processes, so this library needs only the formats (io), not the pipeline.
hoikit_library(batch LAYER 7
  SOURCES batch_stages.cc session_task.cc local_batch.cc slurm_commands.cc slurm_batch.cc
  DEPS io)

hoikit_test(batch
  SOURCES batch_stages_test.cc slurm_commands_test.cc session_task_test.cc
  DEPS batch testing)
