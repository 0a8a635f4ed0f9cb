<world>
    <group>
        <models>
            <model primitive="sphere" radius="1" slices="8" stacks="6" />
            <model primitive="SPHERE" stacks="6" slices="8" radius="1.0" />
            <model primitive="torus" radius="2" tube="0.5" slices="12" stacks="6" />
        </models>
    </group>
</world>