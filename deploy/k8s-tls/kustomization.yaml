# The cluster of deploy/k8s with TLS, mutual TLS and a bearer token on every
# channel (README.md, "Securing a cluster"): the coordinator and the workers
# serve TLS and accept only peers holding a certificate of the cluster's CA,
# every call of our own services needs the token, and the probes, which
# Kubernetes' native gRPC probes cannot make over TLS, run neuroaction-health
# in the container with the node's certificate.
#
# The certificates and the token come from a Secret you create first, with the
# files made as README.md shows; one node certificate serves every pod, so its
# subjectAltName must name DNS:neuroaction-worker (what the coordinator dials),
# DNS:neuroaction-coordinator (what workers and neuroaction-status dial) and
# DNS:localhost (what the probes dial):
#
#   kubectl create secret generic neuroaction-tls \
#     --from-file=ca.pem --from-file=node.pem --from-file=node.key --from-file=token
#   kubectl kustomize deploy/k8s-tls        # render
#   kubectl apply -k deploy/k8s-tls         # run
#
# Written for the kustomize inside kubectl >= 1.20 (Debian 12's
# kubernetes-client), hence bases/patchesJson6902; newer kubectl accept them
# with a deprecation warning.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
bases:
  - ../k8s
patchesJson6902:
  - target:
      group: apps
      version: v1
      kind: Deployment
      name: neuroaction-worker
    path: worker-tls.yaml
  - target:
      group: batch
      version: v1
      kind: Job
      name: neuroaction-coordinator
    path: coordinator-tls.yaml
