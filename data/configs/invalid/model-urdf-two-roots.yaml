# expect: urdf-two-roots.urdf: urdfdom rejects the URDF: Failed to find root link: Two root links found: [B] and [hub]
# Mistake: in the model file: its URDF has two root links, which urdfdom rejects.
model: ../../models/invalid/urdf-two-roots.yaml
environment:
  type: space
