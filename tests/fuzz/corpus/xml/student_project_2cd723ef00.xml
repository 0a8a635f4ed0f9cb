<scene>
    <group>
        <color R="0" G="255" B="0" />
        <models><model file="../../models/planet.obj" /></models>
    </group>
</scene>
