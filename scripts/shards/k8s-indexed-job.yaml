# A campaign split into 8 shards as a Kubernetes Indexed Job: pod k runs shard k+1 of 8 into its
# own database on a shared volume; `hilbench merge` combines them afterwards (see docs/campaign.md).
apiVersion: batch/v1
kind: Job
metadata:
  name: hilbench-sensor-dropouts
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimit: 16          # a killed pod is retried; the shard resumes from its database
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: hilbench
          image: registry.example.com/hilbench:latest   # an image with hilbench built (scripts/setup.sh + build)
          command: ["/bin/sh", "-c"]
          args:
            - >-
              hilbench campaign fault_injection/campaigns/sensor_dropouts.yaml
              --shard $((JOB_COMPLETION_INDEX + 1))/8 --jobs 4 --quiet
              --out /results/runs --db /results/shard-$((JOB_COMPLETION_INDEX + 1)).db
          resources: {requests: {cpu: "4"}}
          volumeMounts: [{name: results, mountPath: /results}]
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: hilbench-results}
