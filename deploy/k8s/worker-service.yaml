# Headless: no virtual IP, the DNS name neuroaction-worker resolves to every
# ready worker pod, and the coordinator spreads batches over all of them.
apiVersion: v1
kind: Service
metadata:
  name: neuroaction-worker
  labels:
    app.kubernetes.io/name: neuroaction
    app.kubernetes.io/component: worker
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: neuroaction
    app.kubernetes.io/component: worker
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
