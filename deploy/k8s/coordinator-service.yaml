# The coordinator's address inside the cluster: status queries
# (neuroaction-status --coordinator neuroaction-coordinator:50050, or through
# `kubectl port-forward service/neuroaction-coordinator 50050`) and workers
# started with --coordinator.
apiVersion: v1
kind: Service
metadata:
  name: neuroaction-coordinator
  labels:
    app.kubernetes.io/name: neuroaction
    app.kubernetes.io/component: coordinator
spec:
  selector:
    app.kubernetes.io/name: neuroaction
    app.kubernetes.io/component: coordinator
  ports:
    - name: grpc
      port: 50050
      targetPort: grpc
      protocol: TCP
