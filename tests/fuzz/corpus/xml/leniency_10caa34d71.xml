<world>
    <group>
        <models>
            <model file="a.3d" />
        </models>
    <group>
        <models><model file="b.3d" /></models>
    </group>
</world>