name: chair-silla-blanca
roles: ["furniture"]
description: "Chair (Living room), the catalogue's sillaBlanca; unseen by every pair."
dimensions: [0.505, 0.584, 0.85]
licence: CC0-1.0
attribution: "Jviersalas"
real:
  package: sweethome3d-furniture
  archive: /usr/share/sweethome3d/furniture/BlendSwap-CC-0.sh3f
  path: blendswap-cc-0/sillaBlanca/sillaBlanca.obj
  up: y
  size: [0.505, 0.584, 0.85]
  licence: CC0-1.0
  creator: "Jviersalas (Chair, Sweet Home 3D catalogue BlendSwap-CC-0.sh3f)"
furniture:
  kind: chair
  model: "Blend Swap CC-0#sillaBlanca"
