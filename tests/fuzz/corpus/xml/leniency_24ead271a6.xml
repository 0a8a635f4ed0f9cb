<world>
    <group><color R="1" G="0.6" B="0" /><models><model file="a.3d" /></models>
        <group><color R="255" G="51" B="0" /><models><model file="b.3d" r="0" g="0" b="255" /></models></group>
    </group>
</world>