<world>
    <skybox right="px.png" left="nx.png" top="py.png" bottom="ny.png" front="pz.png" back="nz.png" />
</world>