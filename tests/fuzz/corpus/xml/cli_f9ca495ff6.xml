<world>
    <group>
        <models>
            <model file="x.3d" />
        </models>
    </group>
</world>
