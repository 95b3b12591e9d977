# The run directory (summary.json, front.csv, policies/, run.sqlite) outlives
# the coordinator pod; a restarted pod resumes from run.sqlite.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: neuroaction-runs
  labels:
    app.kubernetes.io/name: neuroaction
spec:
  accessModes: ["ReadWriteOnce"]
  resources:
    requests:
      storage: 1Gi
