# NeuroAction on Kubernetes: a coordinator Job and a Deployment of stateless
# evaluation workers behind a headless Service (one DNS A record per ready
# worker pod, which the coordinator's dns:/// resolver re-resolves as workers
# come and go).
#
#   kubectl kustomize deploy/k8s            # render
#   kubectl apply -k deploy/k8s             # run (push the image first, see README.md "Deploy")
#   kubectl scale deployment/neuroaction-worker --replicas=8
#
# Written for the kustomize inside kubectl >= 1.20 (Debian 12's kubernetes-client).
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - worker-deployment.yaml
  - worker-service.yaml
  - coordinator-job.yaml
  - coordinator-service.yaml
  - runs-pvc.yaml
# The experiment the Job runs; edit experiment.json (proto/experiment.proto's
# JSON form). The generated name carries a content hash, so a changed config
# is a new ConfigMap and kustomize rewrites the Job's reference to it.
configMapGenerator:
  - name: neuroaction-experiment
    files:
      - experiment.json
# Where your cluster pulls the image from: `kustomize edit set image
# neuroaction=REGISTRY/neuroaction:TAG`, or edit newName/newTag here.
images:
  - name: neuroaction
    newName: localhost/neuroaction
    newTag: latest
